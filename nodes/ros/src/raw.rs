//! Subscriptions that keep the serialized bytes (for recording): a RustDDS
//! deserializer adapter that decodes nothing.

use std::convert::Infallible;

use ros2_client::dds::rustdds::RepresentationIdentifier;
use ros2_client::dds::rustdds::bytes::Bytes;
use ros2_client::dds::rustdds::no_key::{
    Decode, DefaultDecoder, DeserializerAdapter, SerializerAdapter,
};

/// A message's payload as it came off the wire, with its 4-byte encapsulation header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RawCdr(pub Vec<u8>);

/// Keeps the bytes; CDR in either byte order.
pub struct RawAdapter;

/// The decoder [`RawAdapter`] hands ros2-client: the payload as it came.
#[derive(Clone, Copy)]
pub struct RawDecoder;

impl DeserializerAdapter<RawCdr> for RawAdapter {
    type Error = Infallible;
    type Decoded = RawCdr;

    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &[
            RepresentationIdentifier::CDR_LE,
            RepresentationIdentifier::CDR_BE,
        ]
    }

    fn transform_decoded(decoded: RawCdr) -> RawCdr {
        decoded
    }
}

impl<'de> Decode<'de, RawCdr> for RawDecoder {
    type Error = Infallible;

    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<RawCdr, Infallible> {
        let mut bytes = Vec::with_capacity(input.len() + 4);
        bytes.extend_from_slice(&encoding.to_bytes());
        bytes.extend_from_slice(&[0, 0]);
        bytes.extend_from_slice(input);
        Ok(RawCdr(bytes))
    }
}

impl DefaultDecoder<RawCdr> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

/// Sends the bytes as they are (for replaying bags): the payload must be little-endian
/// CDR; its 4-byte encapsulation header is dropped, RustDDS writes its own.
pub struct RawWriterAdapter;

impl SerializerAdapter<RawCdr> for RawWriterAdapter {
    type Error = Infallible;

    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }

    fn to_bytes(value: &RawCdr) -> Result<Bytes, Infallible> {
        Ok(Bytes::copy_from_slice(value.0.get(4..).unwrap_or(&[])))
    }
}

/// An RTPS timestamp (seconds and a 2^-32 fraction) in nanoseconds since the epoch.
pub fn rtps_nanos(ticks: u64) -> u64 {
    let secs = ticks >> 32;
    let frac = ticks & 0xffff_ffff;
    secs * 1_000_000_000 + ((frac * 1_000_000_000) >> 32)
}

/// `pkg::msg::dds_::Type_` as `pkg/msg/Type`, if it is one.
pub fn ros_type_name(dds: &str) -> Option<String> {
    let (pkg, rest) = dds.split_once("::msg::dds_::")?;
    let ty = rest.strip_suffix('_')?;
    (!pkg.is_empty() && !ty.is_empty()).then(|| format!("{pkg}/msg/{ty}"))
}

/// `pkg/msg/Type` as DDS writes it, `pkg::msg::dds_::Type_`.
pub fn dds_type_name(ros: &str) -> Option<String> {
    let (pkg, ty) = ros.split_once("/msg/")?;
    (!pkg.is_empty() && !ty.is_empty() && !ty.contains('/'))
        .then(|| format!("{pkg}::msg::dds_::{ty}_"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_times() {
        assert_eq!(
            ros_type_name("nav_msgs::msg::dds_::OccupancyGrid_").as_deref(),
            Some("nav_msgs/msg/OccupancyGrid")
        );
        assert_eq!(
            ros_type_name("rcl_interfaces::srv::dds_::GetParameters_Request_"),
            None
        );
        assert_eq!(ros_type_name("Foo"), None);
        assert_eq!(
            dds_type_name("rc_msgs/msg/NextCell").as_deref(),
            Some("rc_msgs::msg::dds_::NextCell_")
        );
        assert_eq!(dds_type_name("rc_msgs/NextCell"), None);
        assert_eq!(rtps_nanos((3 << 32) | (1 << 31)), 3_500_000_000);
        let raw = RawDecoder
            .decode_bytes(&[7, 8], RepresentationIdentifier::CDR_LE)
            .unwrap();
        assert_eq!(raw.0, [0, 1, 0, 0, 7, 8]);
    }
}
