//! The messages between the app's page and its model worker (`app-worker`), in one place.
//!
//! A message is a small JSON header, written and read only by this module's types, beside the
//! bulk data as transferred buffers (never copied, never JSON): the file's bytes on the way in, the
//! frame times (`Float64Array`) and estimates (`Float32Array`, `y_o, y_c` per frame) on the way
//! out. On the wire, between `postMessage` calls:
//!
//! - page → worker: `{id, request: <Request JSON>, bytes: ArrayBuffer}`;
//! - worker → page: `{id, reply: <Reply JSON>, times?, estimates?}`, any number of
//!   [`Reply::Progress`] before the last reply of a request;
//! - or, when the worker's wasm instance trapped (a Rust panic, which wasm32 cannot unwind) and can
//!   no longer run Rust: `{id, crashed: <message>}`, written by `worker.js` itself, after which
//!   the worker closes and the page starts a fresh one.

use serde::{Deserialize, Serialize};

use crate::metrics::Scores;

/// What the page asks of the worker. The file's bytes travel beside it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Request {
    /// Load the ONNX model in the bytes for the estimates that follow.
    LoadModel,
    /// Run the loaded model over the recording in the bytes; `name` says its format
    /// ([`crate::format::named::RecordingFormat::of_name`]).
    Estimate {
        /// The recording's file name, or `folder/` for a folder of per-stream CSV files.
        name: String,
    },
}

/// What the worker answers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Reply {
    /// Frames estimated so far of the total; more replies follow.
    Progress {
        /// Frames estimated.
        done: usize,
        /// Frames in the recording.
        total: usize,
    },
    /// The model loaded.
    ModelLoaded {
        /// The model in one line: features, frame rate, streaming or batch only.
        summary: String,
    },
    /// The estimates are in the message's `times` and `estimates` arrays; these are their scores.
    Estimated {
        /// R² and RMSE, over the whole recording and per modality segment.
        scores: ScoreTable,
    },
    /// The request failed; the message says why.
    Failed {
        /// What went wrong, for the page to show.
        message: String,
    },
}

/// R² and RMSE of both targets (`[y_o, y_c]`), `None` where a target has no ground truth.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScoreTable {
    /// Over the whole recording.
    pub whole: [Option<Scores>; 2],
    /// Per modality segment, in the recording's segment order.
    pub segments: Vec<[Option<Scores>; 2]>,
}

impl ScoreTable {
    /// The table of these scores; a non-finite score (which JSON cannot carry) counts as missing.
    pub fn new(whole: [Option<Scores>; 2], segments: Vec<[Option<Scores>; 2]>) -> ScoreTable {
        let finite = |pair: [Option<Scores>; 2]| {
            pair.map(|s| s.filter(|s| s.r2.is_finite() && s.rmse.is_finite()))
        };
        ScoreTable {
            whole: finite(whole),
            segments: segments.into_iter().map(finite).collect(),
        }
    }
}

/// A header the other side could not read: a bug in one of the two, or mismatched versions.
#[derive(Debug, thiserror::Error)]
#[error("the model worker's message could not be read ({0}); reload the page")]
pub struct ProtocolError(#[from] serde_json::Error);

macro_rules! json_header {
    ($ty:ty) => {
        impl $ty {
            /// The JSON header for `postMessage`.
            pub fn to_json(&self) -> String {
                serde_json::to_string(self).expect("protocol types always serialise")
            }

            /// Reads a header written by [`Self::to_json`].
            ///
            /// Errors when `json` is not such a header.
            pub fn from_json(json: &str) -> Result<Self, ProtocolError> {
                Ok(serde_json::from_str(json)?)
            }
        }
    };
}
json_header!(Request);
json_header!(Reply);

/// The estimates array (`y_o, y_c` interleaved) as pairs; a trailing odd value is dropped.
pub fn estimate_pairs(flat: &[f32]) -> Vec<[f32; 2]> {
    flat.chunks_exact(2)
        .map(|pair| [pair[0], pair[1]])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_round_trip_with_their_kind_named() {
        for (request, json) in [
            (Request::LoadModel, r#"{"kind":"load_model"}"#),
            (
                Request::Estimate {
                    name: "session-b/".into(),
                },
                r#"{"kind":"estimate","name":"session-b/"}"#,
            ),
        ] {
            assert_eq!(request.to_json(), json);
            assert_eq!(Request::from_json(json).unwrap(), request);
        }
    }

    #[test]
    fn scores_round_trip_exactly_and_missing_ones_stay_missing() {
        let scores = ScoreTable {
            whole: [
                Some(Scores {
                    r2: 0.953_123_456_789_012_3,
                    rmse: 0.1 + 0.2,
                }),
                None,
            ],
            segments: vec![[
                None,
                Some(Scores {
                    r2: -3.5e-7,
                    rmse: 1e300,
                }),
            ]],
        };
        let reply = Reply::Estimated { scores };
        assert_eq!(Reply::from_json(&reply.to_json()).unwrap(), reply);
    }

    #[test]
    fn non_finite_scores_count_as_missing() {
        let inf = Some(Scores {
            r2: 0.5,
            rmse: f64::INFINITY,
        });
        let table = ScoreTable::new([inf, None], vec![[None, inf]]);
        assert_eq!(table, ScoreTable::new([None, None], vec![[None, None]]));
    }

    #[test]
    fn every_reply_round_trips() {
        for reply in [
            Reply::Progress { done: 3, total: 9 },
            Reply::ModelLoaded {
                summary: "10 features, 50 Hz, streaming".into(),
            },
            Reply::Failed {
                message: "no model is loaded".into(),
            },
        ] {
            assert_eq!(Reply::from_json(&reply.to_json()).unwrap(), reply);
        }
    }

    #[test]
    fn a_foreign_header_is_an_error_that_says_what_to_do() {
        let error = Reply::from_json(r#"{"kind":"estimates","times":[]}"#).unwrap_err();
        assert!(error.to_string().contains("reload the page"), "{error}");
        assert!(Request::from_json("not json").is_err());
    }

    #[test]
    fn estimates_pair_up() {
        assert_eq!(
            estimate_pairs(&[1.0, 2.0, 3.0, 4.0, 5.0]),
            vec![[1.0, 2.0], [3.0, 4.0]]
        );
    }
}
