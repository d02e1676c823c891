//! CDR serialized payloads as DDS and rosbag2 carry them: a 4-byte encapsulation header
//! (CDR little endian: `00 01 00 00`) and the plain CDR body.

use byteorder::{BigEndian, LittleEndian};
use cdr_encoding::{from_bytes, to_vec};
use thiserror::Error;

use crate::Message;

const CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// Why bytes are not a message of the type asked for, or a message not bytes.
#[derive(Debug, Error)]
pub enum CdrError {
    /// Fewer bytes than the encapsulation header.
    #[error("payload of {0} bytes is shorter than the 4-byte encapsulation header")]
    Short(usize),
    /// An encapsulation other than plain CDR (these two header bytes).
    #[error("unknown encapsulation {0:02x?} (expected plain CDR, little or big endian)")]
    Encapsulation([u8; 2]),
    #[error("{type_name}: {source}")]
    /// The body does not decode as the type.
    Decode {
        /// The type asked for.
        type_name: String,
        /// The decoder's error.
        source: cdr_encoding::Error,
    },
    #[error("{type_name}: {source}")]
    /// The message does not encode (a sequence too long for CDR's 32-bit length).
    Encode {
        /// The type.
        type_name: String,
        /// The encoder's error.
        source: cdr_encoding::Error,
    },
}

/// A message's serialized payload, little endian, with its encapsulation header.
pub fn to_cdr<M: Message>(message: &M) -> Result<Vec<u8>, CdrError> {
    let body = to_vec::<M, LittleEndian>(message).map_err(|source| CdrError::Encode {
        type_name: M::TYPE.to_string(),
        source,
    })?;
    let mut out = Vec::with_capacity(4 + body.len());
    out.extend_from_slice(&CDR_LE);
    out.extend_from_slice(&body);
    Ok(out)
}

/// Decodes a serialized payload (either byte order).
pub fn from_cdr<M: Message>(payload: &[u8]) -> Result<M, CdrError> {
    if payload.len() < 4 {
        return Err(CdrError::Short(payload.len()));
    }
    let decode = |r: Result<(M, usize), cdr_encoding::Error>| {
        r.map(|(m, _)| m).map_err(|source| CdrError::Decode {
            type_name: M::TYPE.to_string(),
            source,
        })
    };
    match [payload[0], payload[1]] {
        [0x00, 0x01] => decode(from_bytes::<M, LittleEndian>(&payload[4..])),
        [0x00, 0x00] => decode(from_bytes::<M, BigEndian>(&payload[4..])),
        other => Err(CdrError::Encapsulation(other)),
    }
}
