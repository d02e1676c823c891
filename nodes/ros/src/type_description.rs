//! `<node>/get_type_description`, which every Jazzy node serves (REP 2011): the
//! description, and on request the `.msg` sources, of a type given by its RIHS01 hash,
//! from [`rc_msgs::type_hash`]. rcl answers for the types the node uses; this answers
//! for every type of `msgs/` (a superset: the suite's nodes share one set of types).

use crate::action::Wire;
use crate::error::Result;
use crate::lifecycle::Service;
use crate::node::SuiteNode;
use rc_msgs::definitions::{DEFINITIONS, MessageType};
use rc_msgs::standard::type_description_interfaces::srv::{
    GET_TYPE_DESCRIPTION, GetTypeDescriptionRequest, GetTypeDescriptionResponse,
};
use rc_msgs::type_hash::{type_description, type_hash, type_sources};

/// rcl's answer to a request, for the types of `msgs/`.
pub fn answer(request: &GetTypeDescriptionRequest) -> GetTypeDescriptionResponse {
    let failed = |reason: &str| GetTypeDescriptionResponse {
        failure_reason: reason.into(),
        ..GetTypeDescriptionResponse::default()
    };
    if !request.type_hash.starts_with("RIHS01_") || request.type_hash.len() != 7 + 64 {
        return failed("Failed to parse type hash");
    }
    let found: Option<MessageType> = DEFINITIONS
        .iter()
        .map(|(t, _)| *t)
        .find(|t| type_hash(*t).is_ok_and(|h| h == request.type_hash));
    let Some(ty) = found else {
        return failed("Type not currently in use by this node");
    };
    let (Ok(description), Ok(sources)) = (type_description(ty), type_sources(ty)) else {
        return failed("Type not currently in use by this node");
    };
    GetTypeDescriptionResponse {
        successful: true,
        failure_reason: String::new(),
        type_description: description,
        type_sources: if request.include_type_sources {
            sources
        } else {
            Vec::new()
        },
        extra_information: Vec::new(),
    }
}

impl SuiteNode {
    /// Serves `<node>/get_type_description` from a task of its own, for the node's life.
    pub(crate) fn serve_type_descriptions(&mut self) -> Result<()> {
        let server: Service<GetTypeDescriptionRequest, GetTypeDescriptionResponse> =
            self.private_server("type_description_interfaces", GET_TYPE_DESCRIPTION)?;
        tokio::spawn(async move {
            loop {
                match server.async_receive_request().await {
                    Ok((id, Wire(request))) => {
                        if let Err(e) = server.async_send_response(id, Wire(answer(&request))).await
                        {
                            tracing::warn!("get_type_description: no answer sent: {e:?}");
                        }
                    }
                    Err(e) => {
                        // A malformed request; pause, so that a stream of them cannot spin.
                        tracing::warn!("get_type_description: {e:?}");
                        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
                    }
                }
            }
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_known_hash_is_described_and_an_unknown_one_is_not() {
        let ty = MessageType::parse("rc_msgs/msg/NextCell").unwrap();
        let hash = type_hash(ty).unwrap();
        let got = answer(&GetTypeDescriptionRequest {
            type_name: ty.to_string(),
            type_hash: hash.clone(),
            include_type_sources: true,
        });
        assert!(got.successful);
        assert_eq!(
            got.type_description.type_description.type_name,
            "rc_msgs/msg/NextCell"
        );
        let names: Vec<&str> = got
            .type_sources
            .iter()
            .map(|s| s.type_name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "rc_msgs/msg/NextCell",
                "builtin_interfaces/msg/Time",
                "std_msgs/msg/Header"
            ]
        );
        let without = answer(&GetTypeDescriptionRequest {
            type_hash: hash,
            ..GetTypeDescriptionRequest::default()
        });
        assert!(without.successful && without.type_sources.is_empty());
        let unknown = format!("RIHS01_{}", "0".repeat(64));
        let got = answer(&GetTypeDescriptionRequest {
            type_hash: unknown,
            ..GetTypeDescriptionRequest::default()
        });
        assert_eq!(
            (got.successful, got.failure_reason.as_str()),
            (false, "Type not currently in use by this node")
        );
        let got = answer(&GetTypeDescriptionRequest::default());
        assert_eq!(got.failure_reason, "Failed to parse type hash");
    }
}
