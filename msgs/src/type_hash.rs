//! ROS 2's type hashes (REP 2011, "RIHS01"), computed from the `.msg` text as rosidl's
//! `rosidl_generator_type_description` computes them: the type's description and those
//! of every type it refers to, as JSON in Python's `json.dumps` layout, without default
//! values, hashed with SHA-256. rmw announces the hash of each endpoint's type, and
//! `ros2 topic info -v` shows it.

use std::collections::BTreeMap;
use std::fmt::Write;

use sha2::{Digest, Sha256};
use thiserror::Error;

use crate::definitions::MessageType;
use crate::standard::type_description_interfaces::{
    Field, FieldType, IndividualTypeDescription, TypeDescription, TypeSource,
};

/// A definition the hash cannot be computed from.
#[derive(Debug, Error, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: what the message names
pub enum TypeHashError {
    /// A field's type is neither a primitive nor a message type of `msgs/`.
    #[error("{ty}: field {field} has type {field_type}, which msgs/ does not define")]
    UnknownType {
        ty: String,
        field: String,
        field_type: String,
    },
    /// A line that is neither a field nor a constant.
    #[error("{ty}: cannot read the line {line:?}")]
    Line { ty: String, line: String },
}

/// `FieldType` ids of `type_description_interfaces` for a value type (before the array
/// or sequence offset).
fn value_type_id(base: &str) -> Option<u8> {
    Some(match base {
        "int8" => 2,
        "uint8" | "char" => 3,
        "int16" => 4,
        "uint16" => 5,
        "int32" => 6,
        "uint32" => 7,
        "int64" => 8,
        "uint64" => 9,
        "float32" => 10,
        "float64" => 11,
        "bool" => 15,
        "byte" => 16,
        "string" => 17,
        "wstring" => 18,
        _ => return None,
    })
}

/// A default value as rosidl writes it into a description: Python's `str` of the value.
fn default_text(base: &str, raw: &str) -> String {
    match base {
        "bool" => match raw {
            "true" | "True" | "1" => "True".into(),
            _ => "False".into(),
        },
        "float32" | "float64" => raw.parse::<f64>().map_or(raw.into(), |v| format!("{v:?}")),
        "string" | "wstring" => raw.trim_matches(['"', '\'']).into(),
        _ => raw.parse::<i64>().map_or(raw.into(), |v| v.to_string()),
    }
}

/// The fields of `ty`'s definition (constants left out, as the description has them).
fn fields(ty: MessageType) -> Result<Vec<Field>, TypeHashError> {
    let mut out = Vec::new();
    for raw in ty.definition().unwrap_or("").lines() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut words = line.split_whitespace();
        let (Some(field_type), Some(name)) = (words.next(), words.next()) else {
            return Err(TypeHashError::Line {
                ty: ty.to_string(),
                line: raw.into(),
            });
        };
        let rest: Vec<&str> = words.collect();
        if name.contains('=') || rest.first().is_some_and(|w| w.starts_with('=')) {
            continue; // a constant
        }
        // `T`, `T[]`, `T[N]`, `T[<=N]`; `T` may be `string<=N`.
        let (element, offset, capacity) = match field_type.split_once('[') {
            None => (field_type, 0, 0),
            Some((element, bound)) => {
                let bound = bound.trim_end_matches(']');
                match bound.strip_prefix("<=") {
                    Some(n) => (element, 96, n.parse().unwrap_or(0)),
                    None if bound.is_empty() => (element, 144, 0),
                    None => (element, 48, bound.parse().unwrap_or(0)),
                }
            }
        };
        let (base, string_capacity) = match element.split_once("<=") {
            Some((base, n)) => (base, n.parse().unwrap_or(0)),
            None => (element, 0),
        };
        let (id, nested_type_name) = match value_type_id(base) {
            // A bounded string is a type of its own.
            Some(id) if string_capacity > 0 => (id + 4, String::new()),
            Some(id) => (id, String::new()),
            None => {
                let qualified = if base.contains('/') {
                    base.to_string()
                } else {
                    format!("{}/{}", ty.package, base)
                };
                let nested =
                    MessageType::parse(&qualified).ok_or_else(|| TypeHashError::UnknownType {
                        ty: ty.to_string(),
                        field: name.into(),
                        field_type: field_type.into(),
                    })?;
                (1, nested.to_string())
            }
        };
        let default_value = if rest.is_empty() || offset != 0 {
            String::new()
        } else {
            default_text(base, &rest.join(" "))
        };
        out.push(Field {
            name: name.into(),
            field_type: FieldType {
                type_id: id + offset,
                capacity,
                string_capacity,
                nested_type_name,
            },
            default_value,
        });
    }
    if out.is_empty() {
        // rosidl gives an empty structure this one member.
        out.push(Field {
            name: "structure_needs_at_least_one_member".into(),
            field_type: FieldType {
                type_id: FieldType::FIELD_TYPE_UINT8,
                ..FieldType::default()
            },
            default_value: String::new(),
        });
    }
    Ok(out)
}

/// One individual type description, as `json.dumps(..., separators=(', ', ': '))`
/// writes it without default values.
fn describe(out: &mut String, d: &IndividualTypeDescription) {
    write!(out, "{{\"type_name\": \"{}\", \"fields\": [", d.type_name).unwrap();
    for (i, f) in d.fields.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        write!(
            out,
            "{{\"name\": \"{}\", \"type\": {{\"type_id\": {}, \"capacity\": {}, \
             \"string_capacity\": {}, \"nested_type_name\": \"{}\"}}}}",
            f.name,
            f.field_type.type_id,
            f.field_type.capacity,
            f.field_type.string_capacity,
            f.field_type.nested_type_name
        )
        .unwrap();
    }
    out.push_str("]}");
}

/// `ty`'s description: its fields and those of every type it refers to, directly or
/// not, sorted by name (as `rosidl_generator_type_description` makes it).
pub fn type_description(ty: MessageType) -> Result<TypeDescription, TypeHashError> {
    let own = fields(ty)?;
    let mut referenced: BTreeMap<String, Vec<Field>> = BTreeMap::new();
    let mut queue: Vec<String> = own
        .iter()
        .map(|f| f.field_type.nested_type_name.clone())
        .collect();
    while let Some(name) = queue.pop() {
        if name.is_empty() || referenced.contains_key(&name) {
            continue;
        }
        let t = MessageType::parse(&name).expect("a nested type of msgs/ (checked in fields)");
        let f = fields(t)?;
        queue.extend(f.iter().map(|f| f.field_type.nested_type_name.clone()));
        referenced.insert(name, f);
    }
    Ok(TypeDescription {
        type_description: IndividualTypeDescription {
            type_name: ty.to_string(),
            fields: own,
        },
        referenced_type_descriptions: referenced
            .into_iter()
            .map(|(type_name, fields)| IndividualTypeDescription { type_name, fields })
            .collect(),
    })
}

/// The `.msg` texts of `ty` and of every type its description refers to, in the
/// description's order, as `GetTypeDescription` returns them.
pub fn type_sources(ty: MessageType) -> Result<Vec<TypeSource>, TypeHashError> {
    let d = type_description(ty)?;
    Ok(std::iter::once(&d.type_description)
        .chain(&d.referenced_type_descriptions)
        .filter_map(|t| {
            let ty = MessageType::parse(&t.type_name)?;
            Some(TypeSource {
                type_name: t.type_name.clone(),
                encoding: "msg".into(),
                raw_file_contents: ty.definition()?.into(),
            })
        })
        .collect())
}

/// The RIHS01 hash of `ty`: `RIHS01_` and 64 hex digits.
pub fn type_hash(ty: MessageType) -> Result<String, TypeHashError> {
    let d = type_description(ty)?;
    let mut text = String::from("{\"type_description\": ");
    describe(&mut text, &d.type_description);
    text.push_str(", \"referenced_type_descriptions\": [");
    for (i, r) in d.referenced_type_descriptions.iter().enumerate() {
        if i > 0 {
            text.push_str(", ");
        }
        describe(&mut text, r);
    }
    text.push_str("]}");
    let digest = Sha256::digest(text.as_bytes());
    let mut hash = String::from("RIHS01_");
    for b in digest {
        write!(hash, "{b:02x}").unwrap();
    }
    Ok(hash)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::definitions::DEFINITIONS;

    #[test]
    fn every_definition_has_a_hash() {
        for (ty, _) in DEFINITIONS {
            let hash = type_hash(*ty).unwrap();
            assert_eq!(hash.len(), 7 + 64, "{ty}");
        }
    }

    /// The hashes that rosidl wrote for ROS 2 Jazzy's own packages (the `.json` beside
    /// each `.msg` of the Jazzy wheels); tests/suite/rclpy.rs compares every type.
    #[test]
    fn known_hashes_of_jazzy_types() {
        for (name, want) in [
            (
                "builtin_interfaces/msg/Time",
                "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197",
            ),
            (
                "std_msgs/msg/Header",
                "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01",
            ),
        ] {
            let ty = MessageType::parse(name).unwrap();
            assert_eq!(type_hash(ty).unwrap(), want, "{name}");
        }
    }
}
