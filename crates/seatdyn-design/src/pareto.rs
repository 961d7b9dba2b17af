//! The non-dominated (Pareto) set of points with `K` objectives, all minimised.
//!
//! The seat's front of power against sag and travel (`seatdyn::sweep::pareto`) is this
//! set over its ε-constraint optima; the definition knows no model.

/// Indices of the points no other point dominates (≤ in every objective, < in one);
/// among exact duplicates the first is kept. Points with a non-finite objective never
/// belong to the front.
///
/// ```
/// use seatdyn_design::pareto::non_dominated;
///
/// // (1, 3) and (3, 1) trade off; (2, 2) beats (3, 3).
/// assert_eq!(non_dominated(&[[1.0, 3.0], [3.0, 1.0], [2.0, 2.0], [3.0, 3.0]]), vec![0, 1, 2]);
/// ```
pub fn non_dominated<const K: usize>(objs: &[[f64; K]]) -> Vec<usize> {
    let dominates = |a: &[f64; K], b: &[f64; K]| {
        a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
    };
    (0..objs.len())
        .filter(|&i| {
            objs[i].iter().all(|x| x.is_finite())
                && !(0..objs.len()).any(|j| {
                    j != i
                        && objs[j].iter().all(|x| x.is_finite())
                        && (dominates(&objs[j], &objs[i]) || (j < i && objs[j] == objs[i]))
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::non_dominated;

    #[test]
    fn dominance_by_hand() {
        // (1,3) and (3,1) trade off; (2,2) too; (3,3) is beaten by (2,2); (1,3) twice
        // keeps the first; NaN never belongs.
        let pts = [
            [1.0, 3.0],
            [3.0, 1.0],
            [2.0, 2.0],
            [3.0, 3.0],
            [1.0, 3.0],
            [f64::NAN, 0.0],
        ];
        assert_eq!(non_dominated(&pts), vec![0, 1, 2]);
        assert_eq!(non_dominated::<2>(&[]), Vec::<usize>::new());
    }
}
