//! "Did you mean": the nearest of a model's names to a mistyped one, for every message that
//! refuses a name (models, parameters, DOFs, inputs, sites), in every front end.

/// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
/// `K_sv1` and `k_sv1` are 0 apart, `K_vs1` and `K_sv1` 1 apart.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}

/// The candidate nearest to `name`, if it is near enough to be a typo: at most a third of
/// the name's length apart (and at least one edit allowed), ties to the first.
pub fn nearest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let limit = (name.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .map(|c| (distance(name, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// ` (did you mean `x`?)` for the nearest candidate, or nothing.
pub fn did_you_mean<'a, I>(name: &str, candidates: I) -> String
where
    I: IntoIterator<Item = &'a str>,
{
    nearest(name, candidates).map_or(String::new(), |c| format!(" (did you mean `{c}`?)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typos_find_their_name_and_strangers_find_none() {
        let names = ["bench-7", "bench-70", "stool-7", "lever-arm"];
        assert_eq!(nearest("bnech-7", names), Some("bench-7"));
        assert_eq!(nearest("benh-70", names), Some("bench-70"));
        assert_eq!(nearest("STOOL-7", names), Some("stool-7"));
        assert_eq!(nearest("pogo-stick", names), None);
        assert_eq!(nearest("k_ab2", ["k_ba2", "c_ba2"]), Some("k_ba2"));
        assert_eq!(did_you_mean("uu", ["u1", "w1"]), " (did you mean `u1`?)");
        assert_eq!(did_you_mean("y9", ["tilt"]), "");
    }
}
