//! `type_description_interfaces` (ROS 2 Jazzy): a type's description as REP 2011 has it,
//! and the `GetTypeDescription` service every Jazzy node offers as
//! `<node>/get_type_description` (`msgs/std/type_description_interfaces/`).
//! [`crate::type_hash`] makes the descriptions and their hashes.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FieldType {
    pub type_id: u8,
    pub capacity: u64,
    pub string_capacity: u64,
    pub nested_type_name: String,
}

impl FieldType {
    pub const FIELD_TYPE_NESTED_TYPE: u8 = 1;
    pub const FIELD_TYPE_UINT8: u8 = 3;
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Field {
    pub name: String,
    #[serde(rename = "type")]
    pub field_type: FieldType,
    pub default_value: String,
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct IndividualTypeDescription {
    pub type_name: String,
    pub fields: Vec<Field>,
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeDescription {
    pub type_description: IndividualTypeDescription,
    pub referenced_type_descriptions: Vec<IndividualTypeDescription>,
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeSource {
    pub type_name: String,
    pub encoding: String,
    pub raw_file_contents: String,
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}

/// `GetTypeDescription`'s type name and its name relative to a node.
pub mod srv {
    use serde::{Deserialize, Serialize};

    use super::{KeyValue, TypeDescription, TypeSource};

    pub const GET_TYPE_DESCRIPTION: (&str, &str) = ("GetTypeDescription", "get_type_description");

    #[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct GetTypeDescriptionRequest {
        pub type_name: String,
        pub type_hash: String,
        pub include_type_sources: bool,
    }

    #[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct GetTypeDescriptionResponse {
        pub successful: bool,
        pub failure_reason: String,
        pub type_description: TypeDescription,
        pub type_sources: Vec<TypeSource>,
        pub extra_information: Vec<KeyValue>,
    }
}
