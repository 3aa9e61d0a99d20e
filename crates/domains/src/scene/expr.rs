//! Number expressions of a scene file: where a number goes, a string such as `"pi/2"`,
//! `"-pi"` or `"2 * reach + 0.1"` may stand instead. The grammar is small and exact:
//!
//! ```text
//! expr   = term   (("+" | "-") term)*
//! term   = factor (("*" | "/") factor)*
//! factor = ("+" | "-") factor | number | name | "(" expr ")"
//! ```
//!
//! A `name` is `pi` or a named constant (letters, digits and `_`, not starting with a
//! digit); a `number` is a decimal as TOML writes one (`2`, `0.5`, `1e-3`). Nothing else
//! (no functions, no powers). The value must be finite: `1/0` is an error, not infinity.
//! Nesting is bounded by [`MAX_EXPRESSION_DEPTH`](super::limits::MAX_EXPRESSION_DEPTH) and
//! length by [`MAX_EXPRESSION_BYTES`](super::limits::MAX_EXPRESSION_BYTES), so a hostile
//! file cannot overflow the stack.

use super::limits::{MAX_EXPRESSION_BYTES, MAX_EXPRESSION_DEPTH};
use std::f64::consts::PI;

/// Why an expression has no value: what is wrong and the 1-based character in the
/// expression where it was seen.
#[derive(Debug, Clone, PartialEq)]
pub struct ExprError {
    /// 1-based character position in the expression.
    pub at: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for ExprError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "at character {}: {}", self.at, self.message)
    }
}

/// Whether `name` may name a constant: an identifier that is not `pi`.
pub fn is_constant_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name != "pi"
}

/// The value of `text`; `lookup` gives a named constant's value (`pi` is built in), or
/// `Err(message)` for an unknown name (e.g. one being defined in terms of itself).
pub fn evaluate(
    text: &str,
    lookup: &mut dyn FnMut(&str) -> Result<f64, String>,
) -> Result<f64, ExprError> {
    if text.len() > MAX_EXPRESSION_BYTES {
        return Err(ExprError {
            at: 1,
            message: format!(
                "{} bytes, an expression may have at most {MAX_EXPRESSION_BYTES}",
                text.len()
            ),
        });
    }
    let mut p = Parser {
        text,
        at: 0,
        depth: 0,
        lookup,
    };
    let value = p.expr()?;
    p.skip_space();
    if p.at < text.len() {
        return Err(p.error(format!("unexpected '{}'", p.rest_char())));
    }
    if !value.is_finite() {
        return Err(ExprError {
            at: 1,
            message: format!("'{text}' is not a finite number (a division by zero?)"),
        });
    }
    Ok(value)
}

/// A recursive-descent parser over `text` from byte `at`.
struct Parser<'t, 'l> {
    text: &'t str,
    at: usize,
    depth: usize,
    lookup: &'l mut dyn FnMut(&str) -> Result<f64, String>,
}

impl Parser<'_, '_> {
    fn error(&self, message: String) -> ExprError {
        ExprError {
            at: self.text[..self.at].chars().count() + 1,
            message,
        }
    }

    fn rest_char(&self) -> char {
        self.text[self.at..].chars().next().unwrap_or(' ')
    }

    fn skip_space(&mut self) {
        let rest = &self.text[self.at..];
        self.at += rest.len() - rest.trim_start().len();
    }

    /// The next non-space byte, consumed when it is one of `ops`.
    fn eat(&mut self, ops: &[u8]) -> Option<u8> {
        self.skip_space();
        let c = *self.text.as_bytes().get(self.at)?;
        ops.contains(&c).then(|| {
            self.at += 1;
            c
        })
    }

    fn expr(&mut self) -> Result<f64, ExprError> {
        let mut value = self.term()?;
        while let Some(op) = self.eat(b"+-") {
            let rhs = self.term()?;
            value = if op == b'+' { value + rhs } else { value - rhs };
        }
        Ok(value)
    }

    fn term(&mut self) -> Result<f64, ExprError> {
        let mut value = self.factor()?;
        while let Some(op) = self.eat(b"*/") {
            let rhs = self.factor()?;
            value = if op == b'*' { value * rhs } else { value / rhs };
        }
        Ok(value)
    }

    fn factor(&mut self) -> Result<f64, ExprError> {
        self.depth += 1;
        if self.depth > MAX_EXPRESSION_DEPTH {
            return Err(self.error(format!("nested more than {MAX_EXPRESSION_DEPTH} deep")));
        }
        let value = self.factor_inner();
        self.depth -= 1;
        value
    }

    fn factor_inner(&mut self) -> Result<f64, ExprError> {
        if let Some(sign) = self.eat(b"+-") {
            let v = self.factor()?;
            return Ok(if sign == b'-' { -v } else { v });
        }
        if self.eat(b"(").is_some() {
            let v = self.expr()?;
            if self.eat(b")").is_none() {
                return Err(self.error("expected ')'".into()));
            }
            return Ok(v);
        }
        let rest = &self.text[self.at..];
        let c = rest.chars().next();
        if c.is_some_and(|c| c.is_ascii_digit() || c == '.') {
            return self.number();
        }
        if c.is_some_and(|c| c.is_ascii_alphabetic() || c == '_') {
            let len = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            let name = &rest[..len];
            if name == "pi" {
                self.at += len;
                return Ok(PI);
            }
            let v = (self.lookup)(name).map_err(|m| self.error(m))?;
            self.at += len;
            return Ok(v);
        }
        Err(self.error(match c {
            None => "expected a number, a name or '(' at the end".into(),
            Some(c) => format!("expected a number, a name or '(', found '{c}'"),
        }))
    }

    /// A decimal number: digits, an optional fraction and an optional exponent.
    fn number(&mut self) -> Result<f64, ExprError> {
        let bytes = self.text.as_bytes();
        let start = self.at;
        let mut end = start;
        let digits = |mut i: usize| {
            while bytes.get(i).is_some_and(u8::is_ascii_digit) {
                i += 1;
            }
            i
        };
        end = digits(end);
        if bytes.get(end) == Some(&b'.') {
            end = digits(end + 1);
        }
        if matches!(bytes.get(end), Some(b'e' | b'E')) {
            let mut e = end + 1;
            if matches!(bytes.get(e), Some(b'+' | b'-')) {
                e += 1;
            }
            if bytes.get(e).is_some_and(u8::is_ascii_digit) {
                end = digits(e);
            }
        }
        let literal = &self.text[start..end];
        let value = literal
            .parse::<f64>()
            .map_err(|_| self.error(format!("'{literal}' is not a number")))?;
        self.at = end;
        Ok(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str) -> Result<f64, ExprError> {
        evaluate(text, &mut |name| match name {
            "reach" => Ok(1.25),
            "two_pi" => Ok(2.0 * PI),
            other => Err(format!("unknown constant '{other}'")),
        })
    }

    #[test]
    fn arithmetic_with_pi_and_constants() {
        assert_eq!(eval("pi").unwrap(), PI);
        assert_eq!(eval("-pi").unwrap(), -PI);
        assert_eq!(eval("pi/2").unwrap(), PI / 2.0);
        assert_eq!(eval(" 2 * reach + 0.1 ").unwrap(), 2.0 * 1.25 + 0.1);
        assert_eq!(eval("1 - 2 - 3").unwrap(), -4.0);
        assert_eq!(eval("8 / 4 / 2").unwrap(), 1.0);
        assert_eq!(eval("2 * (1 + 3)").unwrap(), 8.0);
        assert_eq!(eval("--1").unwrap(), 1.0);
        assert_eq!(eval("1e-3 * 2").unwrap(), 0.002);
        assert_eq!(eval(".5 + 2.").unwrap(), 2.5);
        assert_eq!(eval("two_pi - pi").unwrap(), 2.0 * PI - PI);
        assert_eq!(eval("-3.5").unwrap(), -3.5);
    }

    #[test]
    fn errors_say_where() {
        let e = eval("pi/2x").unwrap_err();
        assert_eq!(e.at, 5);
        assert!(e.message.contains("unexpected 'x'"));
        let e = eval("2 * spam").unwrap_err();
        assert_eq!((e.at, e.message.as_str()), (5, "unknown constant 'spam'"));
        assert!(eval("(1 + 2").unwrap_err().message.contains("expected ')'"));
        assert!(eval("").unwrap_err().message.contains("at the end"));
        assert!(eval("1 +").is_err());
        assert!(eval("2 ^ 3").unwrap_err().message.contains("'^'"));
        assert!(eval("1/0").unwrap_err().message.contains("finite"));
        assert!(eval("pi()").is_err());
    }

    #[test]
    fn hostile_expressions_are_bounded() {
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(eval(&deep).is_err());
        let minus = "-".repeat(MAX_EXPRESSION_DEPTH + 1) + "1";
        assert!(eval(&minus).unwrap_err().message.contains("nested"));
        let nested = format!("{}1{}", "(".repeat(20), ")".repeat(20));
        assert_eq!(eval(&nested).unwrap(), 1.0);
    }

    #[test]
    fn constant_names() {
        assert!(is_constant_name("reach") && is_constant_name("_x2"));
        assert!(!is_constant_name("pi") && !is_constant_name("2x"));
        assert!(!is_constant_name("") && !is_constant_name("a-b"));
    }
}
