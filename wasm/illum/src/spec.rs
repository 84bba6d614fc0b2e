//! Parameter specifications: which fields a scene file, a widget or `--params` may set, of what
//! type, within which range — written once per parameter type and used for everything else:
//!
//! - [`parse`] checks a JSON text against the spec before deserializing it, so every error names
//!   the full path of the field (`objects[2].radius: must be > 0`, `materials.glass.kdd: unknown
//!   field`), even inside tagged objects where serde's own errors lose the path;
//! - [`validate`] checks a value built in Rust the same way;
//! - [`sanitize`] restores a widget's state from a link field by field: what passes is kept, what
//!   does not falls back to the default and is named, so a link the page accepts is exactly one
//!   the core accepts;
//! - the catalog publishes the specs (with the defaults) to the front end, whose sliders take their
//!   ranges from them instead of copying numbers.
//!
//! A spec describes the JSON form: numbers are `f64`, vectors fixed-length arrays of numbers.

use crate::error::{fmt_num, Error};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The type and range of one value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Kind {
    /// A finite number in `[min, max]` (or `(min, max]` when `exclusive_min`).
    Number {
        min: f64,
        max: f64,
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        exclusive_min: bool,
    },
    /// A whole number in `[min, max]`.
    Integer {
        min: f64,
        max: f64,
    },
    Boolean,
    /// One of the given strings.
    Choice {
        options: Vec<String>,
    },
    /// Any string of at most `max_len` characters.
    Text {
        max_len: u32,
    },
    /// `len` numbers, each in `[min, max]`; with `nonzero`, not all zero (a direction).
    Vector {
        len: u32,
        min: f64,
        max: f64,
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        nonzero: bool,
    },
    /// A coefficient or intensity: one number for grey or an `[r, g, b]` triple, each in
    /// `[min, max]`.
    Colour {
        min: f64,
        max: f64,
    },
    /// A list of at most `max_len` numbers, each in `[min, max]` (mesh positions, indices).
    Numbers {
        max_len: u32,
        min: f64,
        max: f64,
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        integer: bool,
    },
    /// An object with exactly these optional fields (absent ones take their defaults).
    Object {
        fields: Vec<Field>,
    },
    /// A list of at most `max_len` items.
    List {
        item: Box<Kind>,
        max_len: u32,
    },
    /// An object whose keys are names chosen by the user (`materials`), at most `max_len`.
    Map {
        value: Box<Kind>,
        max_len: u32,
    },
    /// An object with a `tag` field naming its variant, and that variant's fields.
    Tagged {
        tag: String,
        variants: Vec<Variant>,
    },
    /// `null` or the inner kind.
    Optional {
        inner: Box<Kind>,
    },
}

/// A named field of an object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Field {
    pub name: String,
    #[serde(flatten)]
    pub kind: Kind,
    /// The field must be given (it has no default).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub required: bool,
}

/// One variant of a [`Kind::Tagged`] object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Variant {
    pub name: String,
    pub fields: Vec<Field>,
}

/// Shorthands for writing specs.
pub fn number(min: f64, max: f64) -> Kind {
    Kind::Number {
        min,
        max,
        exclusive_min: false,
    }
}

/// A number `> min` and `≤ max` (a radius, a size).
pub fn positive(max: f64) -> Kind {
    Kind::Number {
        min: 0.0,
        max,
        exclusive_min: true,
    }
}

pub fn integer(min: u64, max: u64) -> Kind {
    Kind::Integer {
        min: min as f64,
        max: max as f64,
    }
}

pub fn choice(options: &[&str]) -> Kind {
    Kind::Choice {
        options: options.iter().map(|s| s.to_string()).collect(),
    }
}

/// Three coordinates in `[-bound, bound]`.
pub fn point(bound: f64) -> Kind {
    Kind::Vector {
        len: 3,
        min: -bound,
        max: bound,
        nonzero: false,
    }
}

/// Three coordinates in `[-bound, bound]`, not all zero.
pub fn direction(bound: f64) -> Kind {
    Kind::Vector {
        len: 3,
        min: -bound,
        max: bound,
        nonzero: true,
    }
}

pub fn colour(min: f64, max: f64) -> Kind {
    Kind::Colour { min, max }
}

pub fn object(fields: Vec<Field>) -> Kind {
    Kind::Object { fields }
}

pub fn list(item: Kind, max_len: u32) -> Kind {
    Kind::List {
        item: Box::new(item),
        max_len,
    }
}

pub fn optional(inner: Kind) -> Kind {
    Kind::Optional {
        inner: Box::new(inner),
    }
}

pub fn field(name: &str, kind: Kind) -> Field {
    Field {
        name: name.into(),
        kind,
        required: false,
    }
}

/// A field without a default.
pub fn required(name: &str, kind: Kind) -> Field {
    Field {
        required: true,
        ..field(name, kind)
    }
}

/// A parameter type: its JSON form is described by [`Params::spec`], and rules that involve
/// several fields live in [`Params::check`].
pub trait Params: Serialize + DeserializeOwned + Default + Clone {
    /// The spec of the JSON object (a [`Kind::Object`] or [`Kind::Tagged`]).
    fn spec() -> Kind;

    /// Rules beyond the ranges of single fields (a camera that looks at itself, a material name
    /// that names no material); errors name the field.
    fn check(&self) -> Result<(), Error> {
        Ok(())
    }
}

/// Parses `text` as `P`: the JSON is checked against the spec first (every error names its
/// field's path), then deserialized, then [`Params::check`]ed. `what` names the parameters in
/// messages about the text as a whole (`lambert-sphere parameters: expected a JSON object`).
pub fn parse<P: Params>(what: &str, text: &str) -> Result<P, Error> {
    let value: Value = serde_json::from_str(text)
        .map_err(|e| Error::Invalid(format!("{what}: not valid JSON ({})", short_serde(&e))))?;
    from_value(what, value)
}

/// [`parse`] for a JSON value already read.
pub fn from_value<P: Params>(what: &str, value: Value) -> Result<P, Error> {
    if !value.is_object() {
        return Err(Error::Invalid(format!("{what}: must be a JSON object")));
    }
    P::spec().check("", &value)?;
    let p: P = serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let msg = short_serde(e.inner());
        if path == "." {
            Error::Invalid(format!("{what}: {msg}"))
        } else {
            Error::param(path, msg)
        }
    })?;
    p.check()?;
    Ok(p)
}

/// Checks a value built in Rust against its spec and rules.
pub fn validate<P: Params>(p: &P) -> Result<(), Error> {
    let value = serde_json::to_value(p).map_err(|e| Error::Invalid(e.to_string()))?;
    P::spec().check("", &value)?;
    p.check()
}

/// A state restored from a link: the accepted value and what was not accepted, by field.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sanitized<P> {
    pub value: P,
    pub problems: Vec<String>,
}

/// Builds `P` from a link's JSON field by field, starting from the defaults: each field that keeps
/// the whole value valid (spec and rules) is taken, each one that does not is left at its
/// default and named in `problems`. Nested objects are merged the same way, field by field.
/// Anything that is not an object leaves everything at the defaults.
pub fn sanitize<P: Params>(raw: &Value) -> Sanitized<P> {
    sanitize_from(
        &serde_json::to_value(P::default()).unwrap_or(Value::Null),
        raw,
    )
}

/// [`sanitize`] starting from `defaults` (the JSON of a valid `P`, e.g. a built-in scene a
/// catalog entry presets) instead of `P::default()`.
pub fn sanitize_from<P: Params>(defaults: &Value, raw: &Value) -> Sanitized<P> {
    let mut problems = Vec::new();
    let fallback = || from_value::<P>("defaults", defaults.clone()).unwrap_or_default();
    let Some(fields) = raw.as_object() else {
        if !raw.is_null() {
            problems.push("the state is not a JSON object".to_string());
        }
        return Sanitized {
            value: fallback(),
            problems,
        };
    };
    let mut accepted = defaults.clone();
    merge_fields::<P>(&P::spec(), &mut accepted, &[], fields, &mut problems);
    let value = from_value::<P>("state", accepted).unwrap_or_else(|_| fallback());
    Sanitized { value, problems }
}

/// Merges `fields` into the object at `path` of `accepted` (whose spec is `kind`), one field at a
/// time.
fn merge_fields<P: Params>(
    kind: &Kind,
    accepted: &mut Value,
    path: &[String],
    fields: &serde_json::Map<String, Value>,
    problems: &mut Vec<String>,
) {
    for (key, v) in fields {
        let mut here = path.to_vec();
        here.push(key.clone());
        // An object merged into an object of the spec: go field by field, so one bad number deep
        // inside does not discard its neighbours. (Tagged objects change shape with their tag,
        // lists change length: those are taken or refused whole.)
        if let (Some(sub @ Kind::Object { .. }), Value::Object(inner)) = (kind.field(key), v) {
            if pointer(accepted, &here).is_some_and(Value::is_object) {
                merge_fields::<P>(sub, accepted, &here, inner, problems);
                continue;
            }
        }
        let mut candidate = accepted.clone();
        if let Some(Value::Object(o)) = pointer_mut(&mut candidate, path) {
            o.insert(key.clone(), v.clone());
        }
        match from_value::<P>("state", candidate.clone()) {
            Ok(_) => *accepted = candidate,
            Err(e) => problems.push(e.to_string()),
        }
    }
}

fn pointer<'a>(v: &'a Value, path: &[String]) -> Option<&'a Value> {
    path.iter().try_fold(v, |v, k| v.get(k))
}

fn pointer_mut<'a>(v: &'a mut Value, path: &[String]) -> Option<&'a mut Value> {
    path.iter().try_fold(v, |v, k| v.get_mut(k))
}

/// A serde error without its "at line 1 column 34" (meaningless for a one-line link; files are
/// checked by the spec first, whose messages carry the path instead).
fn short_serde(e: &serde_json::Error) -> String {
    let s = e.to_string();
    match s.find(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}

fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

/// A value's JSON type in words, for "expected a number, got a string".
fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

fn expected(path: &str, what: &str, v: &Value) -> Error {
    Error::param(path, format!("must be {what}, got {}", type_name(v)))
}

fn check_number(
    path: &str,
    v: &Value,
    min: f64,
    max: f64,
    exclusive_min: bool,
) -> Result<f64, Error> {
    let x = v.as_f64().ok_or_else(|| expected(path, "a number", v))?;
    if exclusive_min && x <= min {
        return Err(Error::param(
            path,
            format!("must be > {}, got {}", fmt_num(min), fmt_num(x)),
        ));
    }
    crate::error::check_range(path, x, min, max)?;
    Ok(x)
}

impl Kind {
    /// Checks `v` against this kind; `path` names it in the error (`""` is the root).
    pub fn check(&self, path: &str, v: &Value) -> Result<(), Error> {
        match self {
            Kind::Number {
                min,
                max,
                exclusive_min,
            } => check_number(path, v, *min, *max, *exclusive_min).map(|_| ()),
            Kind::Integer { min, max } => {
                let x = check_number(path, v, *min, *max, false)?;
                if x.fract() != 0.0 {
                    return Err(Error::param(
                        path,
                        format!("must be a whole number, got {}", fmt_num(x)),
                    ));
                }
                Ok(())
            }
            Kind::Boolean => v
                .is_boolean()
                .then_some(())
                .ok_or_else(|| expected(path, "true or false", v)),
            Kind::Choice { options } => {
                let s = v.as_str().ok_or_else(|| expected(path, "a string", v))?;
                if options.iter().any(|o| o == s) {
                    Ok(())
                } else {
                    Err(Error::param(
                        path,
                        format!(
                            "unknown value '{}' (known: {})",
                            clip(s),
                            options.join(", ")
                        ),
                    ))
                }
            }
            Kind::Text { max_len } => {
                let s = v.as_str().ok_or_else(|| expected(path, "a string", v))?;
                if s.chars().count() > *max_len as usize {
                    return Err(Error::param(
                        path,
                        format!("must be at most {max_len} characters long"),
                    ));
                }
                Ok(())
            }
            Kind::Vector {
                len,
                min,
                max,
                nonzero,
            } => {
                let a = v
                    .as_array()
                    .ok_or_else(|| expected(path, &format!("a list of {len} numbers"), v))?;
                if a.len() != *len as usize {
                    return Err(Error::param(
                        path,
                        format!("must be a list of {len} numbers, got {}", a.len()),
                    ));
                }
                let mut all_zero = true;
                for (i, c) in a.iter().enumerate() {
                    let x = check_number(&format!("{path}[{i}]"), c, *min, *max, false)?;
                    all_zero &= x == 0.0;
                }
                if *nonzero && all_zero {
                    return Err(Error::param(path, "must be a non-zero direction"));
                }
                Ok(())
            }
            Kind::Colour { min, max } => match v {
                Value::Array(a) if a.len() == 3 => {
                    for (i, c) in a.iter().enumerate() {
                        check_number(&format!("{path}[{i}]"), c, *min, *max, false)?;
                    }
                    Ok(())
                }
                Value::Number(_) => check_number(path, v, *min, *max, false).map(|_| ()),
                _ => Err(expected(path, "a number or a list [r, g, b]", v)),
            },
            Kind::Numbers {
                max_len,
                min,
                max,
                integer,
            } => {
                let a = v
                    .as_array()
                    .ok_or_else(|| expected(path, "a list of numbers", v))?;
                if a.len() > *max_len as usize {
                    return Err(Error::param(
                        path,
                        format!("must hold at most {max_len} numbers, got {}", a.len()),
                    ));
                }
                for (i, c) in a.iter().enumerate() {
                    let x = check_number(&format!("{path}[{i}]"), c, *min, *max, false)?;
                    if *integer && x.fract() != 0.0 {
                        return Err(Error::param(
                            format!("{path}[{i}]"),
                            format!("must be a whole number, got {}", fmt_num(x)),
                        ));
                    }
                }
                Ok(())
            }
            Kind::Object { fields } => {
                let o = v
                    .as_object()
                    .ok_or_else(|| expected(path, "an object", v))?;
                check_fields(path, o, fields, None)
            }
            Kind::List { item, max_len } => {
                let a = v.as_array().ok_or_else(|| expected(path, "a list", v))?;
                if a.len() > *max_len as usize {
                    return Err(Error::param(
                        path,
                        format!("must hold at most {max_len} items, got {}", a.len()),
                    ));
                }
                for (i, x) in a.iter().enumerate() {
                    item.check(&format!("{path}[{i}]"), x)?;
                }
                Ok(())
            }
            Kind::Map { value, max_len } => {
                let o = v
                    .as_object()
                    .ok_or_else(|| expected(path, "an object", v))?;
                if o.len() > *max_len as usize {
                    return Err(Error::param(
                        path,
                        format!("must hold at most {max_len} entries, got {}", o.len()),
                    ));
                }
                for (k, x) in o {
                    value.check(&join(path, &clip(k)), x)?;
                }
                Ok(())
            }
            Kind::Tagged { tag, variants } => {
                let o = v
                    .as_object()
                    .ok_or_else(|| expected(path, "an object", v))?;
                let names: Vec<&str> = variants.iter().map(|x| x.name.as_str()).collect();
                let t = o
                    .get(tag)
                    .ok_or_else(|| {
                        Error::param(
                            join(path, tag),
                            format!("missing (one of: {})", names.join(", ")),
                        )
                    })?
                    .as_str()
                    .ok_or_else(|| expected(&join(path, tag), "a string", &o[tag]))?;
                let variant = variants.iter().find(|x| x.name == t).ok_or_else(|| {
                    Error::param(
                        join(path, tag),
                        format!("unknown type '{}' (known: {})", clip(t), names.join(", ")),
                    )
                })?;
                check_fields(path, o, &variant.fields, Some(tag))
            }
            Kind::Optional { inner } => {
                if v.is_null() {
                    Ok(())
                } else {
                    inner.check(path, v)
                }
            }
        }
    }

    /// The field `name` of an object kind (or of the variant `variant` of a tagged kind).
    pub fn field(&self, name: &str) -> Option<&Kind> {
        match self {
            Kind::Object { fields } => fields.iter().find(|f| f.name == name).map(|f| &f.kind),
            Kind::Optional { inner } => inner.field(name),
            _ => None,
        }
    }
}

/// A user-supplied name shortened for a message (a megabyte-long key stays one short line).
fn clip(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() <= MAX {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(MAX).collect::<String>())
    }
}

fn check_fields(
    path: &str,
    o: &serde_json::Map<String, Value>,
    fields: &[Field],
    tag: Option<&str>,
) -> Result<(), Error> {
    if let Some(f) = fields
        .iter()
        .find(|f| f.required && !o.contains_key(&f.name))
    {
        return Err(Error::param(
            join(path, &f.name),
            "missing (it has no default)",
        ));
    }
    for (k, x) in o {
        if Some(k.as_str()) == tag {
            continue;
        }
        match fields.iter().find(|f| &f.name == k) {
            Some(f) => f.kind.check(&join(path, k), x)?,
            None => {
                let known: Vec<&str> = fields.iter().map(|f| f.name.as_str()).collect();
                return Err(Error::param(
                    join(path, &clip(k)),
                    format!("unknown field (known: {})", known.join(", ")),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[serde(default, deny_unknown_fields)]
    struct Inner {
        a: f64,
        dir: [f64; 3],
    }
    impl Default for Inner {
        fn default() -> Self {
            Inner {
                a: 0.5,
                dir: [0.0, 0.0, 1.0],
            }
        }
    }
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
    enum Shape {
        Ball { radius: f64 },
        Dot,
    }
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
    #[serde(default, deny_unknown_fields)]
    struct Outer {
        n: u32,
        inner: Inner,
        shapes: Vec<Shape>,
        tint: Option<f64>,
    }
    impl Params for Outer {
        fn spec() -> Kind {
            object(vec![
                field("n", integer(0, 10)),
                field(
                    "inner",
                    object(vec![
                        field("a", number(0.0, 1.0)),
                        field("dir", direction(1e3)),
                    ]),
                ),
                field(
                    "shapes",
                    list(
                        Kind::Tagged {
                            tag: "type".into(),
                            variants: vec![
                                Variant {
                                    name: "ball".into(),
                                    fields: vec![required("radius", positive(10.0))],
                                },
                                Variant {
                                    name: "dot".into(),
                                    fields: vec![],
                                },
                            ],
                        },
                        4,
                    ),
                ),
                field("tint", optional(number(0.0, 2.0))),
            ])
        }
        fn check(&self) -> Result<(), Error> {
            if self.n == 7 && self.inner.a > 0.9 {
                return Err(Error::param("n", "7 needs inner.a ≤ 0.9"));
            }
            Ok(())
        }
    }

    fn err(text: &str) -> String {
        parse::<Outer>("test", text).unwrap_err().to_string()
    }

    #[test]
    fn errors_name_the_full_path() {
        assert_eq!(
            err(r#"{"shapes": [{"type": "dot"}, {"type": "ball", "radius": 0}]}"#),
            "shapes[1].radius: must be > 0, got 0"
        );
        assert_eq!(
            err(r#"{"shapes": [{"type": "ball", "radius": "x"}]}"#),
            "shapes[0].radius: must be a number, got a string"
        );
        assert_eq!(
            err(r#"{"inner": {"aa": 1}}"#),
            "inner.aa: unknown field (known: a, dir)"
        );
        assert_eq!(
            err(r#"{"inner": {"dir": [0, 0, 0]}}"#),
            "inner.dir: must be a non-zero direction"
        );
        assert_eq!(
            err(r#"{"inner": {"dir": [0, 1e7, 0]}}"#),
            "inner.dir[1]: must lie in [-1000, 1000], got 1e7"
        );
        assert_eq!(err(r#"{"n": 2.5}"#), "n: must be a whole number, got 2.5");
        assert_eq!(
            err(r#"{"shapes": [{"type": "cube"}]}"#),
            "shapes[0].type: unknown type 'cube' (known: ball, dot)"
        );
        assert_eq!(
            err(r#"{"n": 7, "inner": {"a": 1}}"#),
            "n: 7 needs inner.a ≤ 0.9"
        );
        assert_eq!(
            err(r#"{"shapes": [{"type": "ball"}]}"#),
            "shapes[0].radius: missing (it has no default)"
        );
        assert_eq!(err("[1]"), "test: must be a JSON object");
        assert!(err("{").starts_with("test: not valid JSON"));
        assert!(parse::<Outer>("test", r#"{"tint": null}"#).is_ok());
        assert!(parse::<Outer>("test", "{}").is_ok());
    }

    #[test]
    fn validate_checks_values_built_in_rust() {
        let mut o = Outer::default();
        assert!(validate(&o).is_ok());
        o.inner.a = 2.0;
        assert_eq!(
            validate(&o).unwrap_err().to_string(),
            "inner.a: must lie in [0, 1], got 2"
        );
    }

    #[test]
    fn sanitize_keeps_what_is_valid_and_names_the_rest() {
        let raw = json!({"n": 3, "inner": {"a": 7, "dir": [1, 0, 0]}, "bogus": 1});
        let s = sanitize::<Outer>(&raw);
        assert_eq!(s.value.n, 3);
        assert_eq!(s.value.inner.a, 0.5, "a is out of range: the default stays");
        assert_eq!(s.value.inner.dir, [1.0, 0.0, 0.0], "its neighbour is kept");
        assert_eq!(s.problems.len(), 2, "{:?}", s.problems);
        assert!(
            s.problems[0].starts_with("bogus: unknown field"),
            "{:?}",
            s.problems
        );
        assert!(s.problems[1].starts_with("inner.a:"), "{:?}", s.problems);
        // A cross-field rule is checked on the merged value.
        let s = sanitize::<Outer>(&json!({"inner": {"a": 0.95}, "n": 7}));
        assert_eq!((s.value.n, s.value.inner.a), (0, 0.95));
        assert_eq!(s.problems, ["n: 7 needs inner.a ≤ 0.9"]);
        let s = sanitize::<Outer>(&json!("x"));
        assert_eq!(s.value, Outer::default());
        assert_eq!(s.problems.len(), 1);
        assert!(sanitize::<Outer>(&Value::Null).problems.is_empty());
    }

    #[test]
    fn long_user_names_stay_short_in_messages() {
        let key = "k".repeat(100_000);
        let text = format!(r#"{{"inner": {{"{key}": 1}}}}"#);
        let e = err(&text);
        assert!(e.len() < 120, "{e}");
    }
}
