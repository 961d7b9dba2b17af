//! Scalar expressions: `+ - * /`, unary minus, parentheses, numbers and `$variables`.
//!
//! A small recursive-descent parser over the characters of one YAML scalar:
//!
//! ```text
//! expr    = term  (('+' | '-') term)*
//! term    = unary (('*' | '/') unary)*
//! unary   = ('-' | '+') unary | primary
//! primary = number | '$' name | '(' expr ')'
//! ```
//!
//! Errors carry the character offset of the offending character so the loader can point
//! at it (`file:line:column`). Parentheses nest at most [`MAX_DEPTH`] deep and a run of
//! signs is read in a loop, so no text can overflow the stack. A literal must be a normal
//! double: `1e400` (infinite) and `1e-400` (rounds to 0) are refused, not read as ∞ or 0.

use std::collections::HashMap;

/// Deepest nesting of parentheses an expression may use.
pub(crate) const MAX_DEPTH: usize = 64;

/// An error at a character offset of the scalar's text.
#[derive(Debug, PartialEq)]
pub(crate) struct ExprError {
    pub offset: usize,
    pub message: String,
}

/// Evaluate `text` with the given variables.
pub(crate) fn eval(text: &str, vars: &HashMap<String, f64>) -> Result<f64, ExprError> {
    let mut p = Parser {
        s: text.chars().collect(),
        i: 0,
        depth: 0,
        vars,
    };
    p.skip_ws();
    if p.i == p.s.len() {
        return Err(p.error("an empty value is not a number".into()));
    }
    let v = p.expr()?;
    p.skip_ws();
    if p.i < p.s.len() {
        let c = p.s[p.i];
        let msg = if c == ')' {
            "unmatched `)`".to_string()
        } else {
            format!("unexpected `{c}` (expected an operator: + - * /)")
        };
        return Err(p.error(msg));
    }
    Ok(v)
}

/// `text` as quoted in a message: whole up to 60 characters, else its first 40 and a
/// count (a megabyte scalar must not make a megabyte message).
pub(crate) fn abbrev(text: &str) -> String {
    let n = text.chars().count();
    if n <= 60 {
        text.to_string()
    } else {
        let head: String = text.chars().take(40).collect();
        format!("{head}… ({n} characters)")
    }
}

/// A literal's value if it is a normal double (or written as zero): `1e400` (infinite) and
/// `1e-400` (rounds to 0, or to a subnormal without precision) are refused with the reason.
pub(crate) fn literal_range(text: &str, v: f64) -> Result<f64, ExprError> {
    let written_zero = !text
        .split(['e', 'E'])
        .next()
        .is_some_and(|m| m.chars().any(|c| ('1'..='9').contains(&c)));
    if v.is_infinite() {
        Err(ExprError {
            offset: 0,
            message: format!(
                "`{}` is beyond double precision (largest 1.8e308)",
                abbrev(text)
            ),
        })
    } else if !written_zero && v.abs() < f64::MIN_POSITIVE {
        Err(ExprError {
            offset: 0,
            message: format!(
                "`{}` is below the smallest normal double (2.2e-308) and would be read as 0 \
                 or without precision; write 0 for zero",
                abbrev(text)
            ),
        })
    } else {
        Ok(v)
    }
}

struct Parser<'v> {
    s: Vec<char>,
    i: usize,
    /// Open parentheses around the current position.
    depth: usize,
    vars: &'v HashMap<String, f64>,
}

impl Parser<'_> {
    fn error(&self, message: String) -> ExprError {
        ExprError {
            offset: self.i,
            message,
        }
    }

    fn skip_ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_whitespace() {
            self.i += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.s.get(self.i).copied()
    }

    fn expr(&mut self) -> Result<f64, ExprError> {
        let mut v = self.term()?;
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.i += 1;
            let r = self.term()?;
            v = if op == '+' { v + r } else { v - r };
        }
        Ok(v)
    }

    fn term(&mut self) -> Result<f64, ExprError> {
        let mut v = self.unary()?;
        while let Some(op @ ('*' | '/')) = self.peek() {
            let at = self.i;
            self.i += 1;
            let r = self.unary()?;
            if op == '*' {
                v *= r;
            } else if r == 0.0 {
                return Err(ExprError {
                    offset: at,
                    message: "division by zero".into(),
                });
            } else {
                v /= r;
            }
        }
        Ok(v)
    }

    fn unary(&mut self) -> Result<f64, ExprError> {
        // A run of signs in a loop, not by recursion: 100 000 `-` must not overflow.
        let mut negate = false;
        while let Some(c @ ('-' | '+')) = self.peek() {
            negate ^= c == '-';
            self.i += 1;
        }
        let v = self.primary()?;
        Ok(if negate { -v } else { v })
    }

    fn primary(&mut self) -> Result<f64, ExprError> {
        match self.peek() {
            None => Err(self.error("the expression ends where a value is expected".into())),
            Some('(') => {
                let open = self.i;
                if self.depth == MAX_DEPTH {
                    return Err(
                        self.error(format!("parentheses nest deeper than {MAX_DEPTH} levels"))
                    );
                }
                self.i += 1;
                self.depth += 1;
                let v = self.expr()?;
                self.depth -= 1;
                if self.peek() != Some(')') {
                    return Err(ExprError {
                        offset: open,
                        message: "unclosed `(`".into(),
                    });
                }
                self.i += 1;
                Ok(v)
            }
            Some('$') => self.variable(),
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) => Err(self.error(format!(
                "unexpected `{c}` (expected a number, `$variable` or `(`)"
            ))),
        }
    }

    fn variable(&mut self) -> Result<f64, ExprError> {
        let start = self.i;
        self.i += 1;
        let from = self.i;
        while self.i < self.s.len() && (self.s[self.i].is_alphanumeric() || self.s[self.i] == '_') {
            self.i += 1;
        }
        let name: String = self.s[from..self.i].iter().collect();
        if name.is_empty() {
            return Err(ExprError {
                offset: start,
                message: "`$` must be followed by a variable name".into(),
            });
        }
        self.vars.get(&name).copied().ok_or(ExprError {
            offset: start,
            message: format!("unknown variable `${name}`"),
        })
    }

    /// Digits with an optional fraction and exponent (`1`, `0.5`, `.5`, `2e-3`).
    fn number(&mut self) -> Result<f64, ExprError> {
        let start = self.i;
        let digits = |p: &mut Self| {
            while p.i < p.s.len() && p.s[p.i].is_ascii_digit() {
                p.i += 1;
            }
        };
        digits(self);
        if self.s.get(self.i) == Some(&'.') {
            self.i += 1;
            digits(self);
        }
        if matches!(self.s.get(self.i), Some('e' | 'E')) {
            let mark = self.i;
            self.i += 1;
            if matches!(self.s.get(self.i), Some('+' | '-')) {
                self.i += 1;
            }
            let before = self.i;
            digits(self);
            if self.i == before {
                self.i = mark; // not an exponent: `2e` leaves `e` to be reported
            }
        }
        let text: String = self.s[start..self.i].iter().collect();
        let v = text.parse::<f64>().map_err(|_| ExprError {
            offset: start,
            message: format!("`{}` is not a number", abbrev(&text)),
        })?;
        literal_range(&text, v).map_err(|e| ExprError {
            offset: start + e.offset,
            message: e.message,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vars() -> HashMap<String, f64> {
        [("angle".to_string(), 21.0), ("x".to_string(), 3.0)]
            .into_iter()
            .collect()
    }

    #[test]
    fn precedence_associativity_and_unary_minus() {
        let v = vars();
        // Values worked by hand from the grammar: * and / bind tighter, left-associative.
        assert_eq!(eval("$angle + 90", &v).unwrap(), 111.0);
        assert_eq!(eval("-$x / 2", &v).unwrap(), -1.5);
        assert_eq!(eval("2 * $x", &v).unwrap(), 6.0);
        assert_eq!(eval("1 - 2 - 3", &v).unwrap(), -4.0);
        assert_eq!(eval("8 / 4 / 2", &v).unwrap(), 1.0);
        assert_eq!(eval("2 + 3 * 4", &v).unwrap(), 14.0);
        assert_eq!(eval("(2 + 3) * 4", &v).unwrap(), 20.0);
        assert_eq!(eval("--2", &v).unwrap(), 2.0);
        assert_eq!(eval("-(1 + $x) * 2", &v).unwrap(), -8.0);
        assert_eq!(eval("1.5e3 / 1e-3", &v).unwrap(), 1.5e6);
        assert_eq!(eval(".5+.25", &v).unwrap(), 0.75);
    }

    #[test]
    fn errors_point_at_the_offending_character() {
        let v = vars();
        let at = |t: &str| eval(t, &v).unwrap_err().offset;
        assert_eq!(at("$angle + "), 9);
        assert_eq!(at("2 * $y"), 4);
        assert_eq!(at("(1 + 2"), 0);
        assert_eq!(at("1 + 2)"), 5);
        assert_eq!(at("1 / (2 - 2)"), 2);
        assert_eq!(at("2 $x"), 2);
        assert_eq!(at("1 + abc"), 4);
        assert_eq!(at("$"), 0);
        assert_eq!(
            eval("2 * $y", &v).unwrap_err().message,
            "unknown variable `$y`"
        );
    }

    /// Issue 27 item 18: 10 000 nested parentheses and 100 000 signs overflowed the
    /// stack (exit 134); item 10: `1e-400` was read as 0 and `1e400` as infinity.
    #[test]
    fn depth_signs_and_literals_at_the_edges_are_bounded() {
        let v = vars();
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        let e = eval(&deep, &v).unwrap_err();
        assert_eq!(e.offset, MAX_DEPTH);
        assert!(e.message.contains("nest deeper than 64"), "{}", e.message);
        let ok = format!("{}2{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(eval(&ok, &v).unwrap(), 2.0);
        // 100 000 minus signs: an even count is the value itself, an odd one its negation.
        assert_eq!(eval(&format!("{}3", "-".repeat(100_000)), &v).unwrap(), 3.0);
        assert_eq!(eval(&format!("{}3", "-".repeat(99_999)), &v).unwrap(), -3.0);
        assert_eq!(
            eval(&format!("{}3", "+-".repeat(50_001)), &v).unwrap(),
            -3.0
        );
        for bad in ["1e-400", "1e-310", "2.5e-320", "1e400", "1e309", "0.1e-307"] {
            let e = eval(bad, &v).unwrap_err();
            assert_eq!(e.offset, 0, "{bad}");
        }
        for (ok, x) in [
            ("0e-400", 0.0),
            ("0.000e999", 0.0),
            ("2.2251e-308", 2.2251e-308),
            ("1.7e308", 1.7e308),
        ] {
            assert_eq!(eval(ok, &v).unwrap(), x, "{ok}");
        }
    }
}
