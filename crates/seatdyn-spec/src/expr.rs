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
//! at it (`file:line:column`).

use std::collections::HashMap;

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

struct Parser<'v> {
    s: Vec<char>,
    i: usize,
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
        match self.peek() {
            Some('-') => {
                self.i += 1;
                Ok(-self.unary()?)
            }
            Some('+') => {
                self.i += 1;
                self.unary()
            }
            _ => self.primary(),
        }
    }

    fn primary(&mut self) -> Result<f64, ExprError> {
        match self.peek() {
            None => Err(self.error("the expression ends where a value is expected".into())),
            Some('(') => {
                let open = self.i;
                self.i += 1;
                let v = self.expr()?;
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
        text.parse::<f64>().map_err(|_| ExprError {
            offset: start,
            message: format!("`{text}` is not a number"),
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
}
