//! Named constants: a scene's `[constants]` table (numbers, or [expressions](super::expr)
//! over `pi` and the other constants), and [`Num`], the number of the file format, which
//! reads either a TOML number or an expression string with the constants in scope.
//!
//! The constants are put in scope for one deserialization by [`with_constants`] (a
//! thread-local, restored afterwards even on a panic), because serde's derived
//! `Deserialize` has no way to pass context down to a field; every number of the format
//! reads through [`Num`], so an expression is accepted wherever a number is, and its error
//! is located at the string by the TOML parser like any other value error.

use super::error::{SceneError, line_column, parse_toml};
use super::expr::{evaluate, is_constant_name};
use super::limits::MAX_CONSTANTS;
use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt;
use std::rc::Rc;
use toml::Spanned;

/// A scene's named constants, evaluated.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Constants {
    values: Rc<BTreeMap<String, f64>>,
}

/// The `[constants]` table of a file, with where each value stands; every other key is
/// ignored here (the format's own structs read them).
#[derive(Deserialize)]
struct ConstantsPart {
    #[serde(default)]
    constants: BTreeMap<String, Spanned<toml::Value>>,
}

/// How far the evaluation of one constant has got.
#[derive(Clone, Copy)]
enum State {
    Evaluating,
    Done(f64),
}

impl Constants {
    /// The value of constant `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(name).copied()
    }

    /// The constants of scene text `text` (`file` names it in errors): every value a
    /// finite number or an expression over `pi` and the other constants, none defined in
    /// terms of itself; errors located at the value.
    pub fn from_text(text: &str, file: &str) -> Result<Self, SceneError> {
        let part: ConstantsPart = parse_toml(text, file)?;
        let raw = part.constants;
        let at = |span: std::ops::Range<usize>, offset: usize, message: String| {
            let (line, column) = line_column(text, span.start);
            SceneError::Parse {
                file: file.to_string(),
                line,
                column: column + offset,
                message,
            }
        };
        if raw.len() > MAX_CONSTANTS {
            let first = raw.values().next().map_or(0..0, Spanned::span);
            return Err(at(
                first,
                0,
                format!(
                    "{} constants, at most {MAX_CONSTANTS} are supported",
                    raw.len()
                ),
            ));
        }
        for (name, value) in &raw {
            if !is_constant_name(name) {
                return Err(at(
                    value.span(),
                    0,
                    format!(
                        "constant '{name}': a constant's name is letters, digits and '_', \
                         not starting with a digit, and not 'pi' (built in)"
                    ),
                ));
            }
        }
        let mut state = BTreeMap::new();
        let mut eval = Evaluation {
            raw: &raw,
            state: &mut state,
            at: &at,
        };
        for name in raw.keys() {
            eval.value(name)?;
        }
        let values = state
            .into_iter()
            .filter_map(|(k, s)| match s {
                State::Done(v) => Some((k, v)),
                State::Evaluating => None,
            })
            .collect();
        Ok(Constants {
            values: Rc::new(values),
        })
    }
}

/// The evaluation of a `[constants]` table, each constant once, in dependency order.
struct Evaluation<'a, F> {
    raw: &'a BTreeMap<String, Spanned<toml::Value>>,
    state: &'a mut BTreeMap<String, State>,
    at: &'a F,
}

impl<F: Fn(std::ops::Range<usize>, usize, String) -> SceneError> Evaluation<'_, F> {
    /// The value of constant `name` (which must be in the table).
    fn value(&mut self, name: &str) -> Result<f64, SceneError> {
        match self.state.get(name) {
            Some(State::Done(v)) => return Ok(*v),
            Some(State::Evaluating) => {
                return Err((self.at)(
                    0..0,
                    0,
                    format!("constant '{name}' is defined in terms of itself"),
                ));
            }
            None => {}
        }
        let raw = self.raw;
        let Some(spanned) = raw.get(name) else {
            return Err((self.at)(0..0, 0, format!("unknown constant '{name}'")));
        };
        self.state.insert(name.to_string(), State::Evaluating);
        let value = match spanned.get_ref() {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(i) => *i as f64,
            toml::Value::String(expr) => {
                // An error inside another constant is already located: kept here and
                // returned as it is.
                let mut inner: Option<SceneError> = None;
                let result = evaluate(expr, &mut |other| match self.state.get(other) {
                    Some(State::Done(v)) => Ok(*v),
                    Some(State::Evaluating) => {
                        Err(format!("constant '{other}' is defined in terms of itself"))
                    }
                    None if self.raw.contains_key(other) => self.value(other).map_err(|e| {
                        inner = Some(e);
                        String::new()
                    }),
                    None => Err(format!(
                        "unknown constant '{other}' (define it under [constants])"
                    )),
                });
                match (result, inner) {
                    (_, Some(e)) => return Err(e),
                    (Ok(v), None) => v,
                    (Err(e), None) => {
                        return Err((self.at)(
                            spanned.span(),
                            e.at,
                            format!("constant '{name}': {}", e.message),
                        ));
                    }
                }
            }
            other => {
                return Err((self.at)(
                    spanned.span(),
                    0,
                    format!(
                        "constant '{name}': a {}, expected a number or an expression \
                         such as \"pi/2\"",
                        other.type_str()
                    ),
                ));
            }
        };
        if !value.is_finite() {
            return Err((self.at)(
                spanned.span(),
                0,
                format!("constant '{name}' must be a finite number, got {value}"),
            ));
        }
        self.state.insert(name.to_string(), State::Done(value));
        Ok(value)
    }
}

thread_local! {
    /// The constants in scope for the deserialization running on this thread.
    static IN_SCOPE: RefCell<Constants> = RefCell::new(Constants::default());
}

/// Runs `f` (a deserialization of scene text) with `constants` in scope for every
/// [`Num`] it reads; the constants in scope before are restored afterwards.
pub fn with_constants<R>(constants: &Constants, f: impl FnOnce() -> R) -> R {
    struct Restore(Option<Constants>);
    impl Drop for Restore {
        fn drop(&mut self) {
            if let Some(c) = self.0.take() {
                IN_SCOPE.with(|s| *s.borrow_mut() = c);
            }
        }
    }
    let before = IN_SCOPE.with(|s| s.replace(constants.clone()));
    let _restore = Restore(Some(before));
    f()
}

/// A number of the scene format: a TOML float or integer, or a string holding an
/// expression (`"pi/2"`, `"-pi"`, `"2 * reach"`) over `pi` and the constants in scope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct NumVisitor;
        impl Visitor<'_> for NumVisitor {
            type Value = Num;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or a number expression (a string such as \"pi/2\")")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Num, E> {
                Ok(Num(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Num, E> {
                IN_SCOPE.with(|s| {
                    let constants = s.borrow();
                    evaluate(v, &mut |name| {
                        constants.get(name).ok_or_else(|| {
                            format!("unknown constant '{name}' (define it under [constants])")
                        })
                    })
                    .map(Num)
                    .map_err(|e| E::custom(format!("in \"{v}\" {e}")))
                })
            }
        }
        d.deserialize_any(NumVisitor)
    }
}

/// `deserialize_with` for an `f64` field read as a [`Num`].
pub(crate) fn num<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Num::deserialize(d).map(|n| n.0)
}

/// `deserialize_with` for an optional `f64` field read as a [`Num`].
pub(crate) fn opt_num<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    Option::<Num>::deserialize(d).map(|n| n.map(|n| n.0))
}

/// `deserialize_with` for an optional list of numbers, each read as a [`Num`].
pub(crate) fn opt_nums<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Vec<f64>>, D::Error> {
    Option::<Vec<Num>>::deserialize(d).map(|v| v.map(|v| v.into_iter().map(|n| n.0).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn constants(table: &str) -> Result<Constants, SceneError> {
        Constants::from_text(&format!("name = \"x\"\n[constants]\n{table}"), "c.toml")
    }

    fn parse_error(table: &str) -> (usize, usize, String) {
        match constants(table) {
            Err(SceneError::Parse {
                line,
                column,
                message,
                ..
            }) => (line, column, message),
            other => panic!("expected a located error, got {other:?}"),
        }
    }

    #[test]
    fn constants_refer_to_pi_and_each_other_in_any_order() {
        let c = constants("quarter = \"half / 2\"\nhalf = \"pi/2\"\nn = 3\nx = -1.5\n").unwrap();
        assert_eq!(c.get("half"), Some(PI / 2.0));
        assert_eq!(c.get("quarter"), Some(PI / 4.0));
        assert_eq!(c.get("n"), Some(3.0));
        assert_eq!(c.get("x"), Some(-1.5));
        assert_eq!(c.get("pi"), None);
        assert_eq!(
            Constants::from_text("a = 1", "c.toml").unwrap(),
            Constants::default()
        );
    }

    #[test]
    fn constant_errors_are_located() {
        let (line, column, message) = parse_error("a = 1\nb = \"a * spam\"\n");
        assert_eq!((line, column), (4, 10));
        assert!(message.contains("unknown constant 'spam'"), "{message}");
        let (line, _, message) = parse_error("a = \"b + 1\"\nb = \"2 * a\"\n");
        assert!(message.contains("defined in terms of itself"), "{message}");
        assert!(line == 3 || line == 4);
        let (line, _, message) = parse_error("pi = 3\n");
        assert_eq!(line, 3);
        assert!(message.contains("not 'pi'"), "{message}");
        assert!(parse_error("a = true\n").2.contains("a boolean"));
        assert!(parse_error("a = \"1/0\"\n").2.contains("finite"));
        assert!(parse_error("a = nan\n").2.contains("finite"));
    }

    #[derive(Deserialize)]
    struct Probe {
        #[serde(deserialize_with = "num")]
        x: f64,
    }

    #[test]
    fn numbers_read_expressions_with_the_constants_in_scope() {
        let c = constants("reach = 1.25\n").unwrap();
        let read = |t: &str| toml::from_str::<Probe>(t).map(|p| p.x);
        let x = with_constants(&c, || read("x = \"2 * reach\"")).unwrap();
        assert_eq!(x, 2.5);
        assert_eq!(read("x = 2").unwrap(), 2.0);
        // Out of scope again: only pi.
        let e = read("x = \"2 * reach\"").unwrap_err();
        assert!(e.message().contains("unknown constant 'reach'"));
        assert_eq!(e.span().map(|s| s.start), Some(4));
        assert_eq!(read("x = \"-pi\"").unwrap(), -PI);
        assert!(
            read("x = true")
                .unwrap_err()
                .message()
                .contains("invalid type")
        );
    }
}
