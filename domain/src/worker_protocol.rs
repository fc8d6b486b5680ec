//! The messages between the app's page and its model worker (`app-worker`), in one place.
//!
//! A message is a small JSON header, written and read only by this module's types, beside the
//! bulk data as transferred buffers (never copied, never JSON): the file's bytes on the way in, the
//! frame times (`Float64Array`) and estimates (`Float32Array`, `y_o, y_c` per frame) on the way
//! out. On the wire, between `postMessage` calls:
//!
//! - page → worker: `{id, request: <Request JSON>, bytes: ArrayBuffer}`, the bytes a file's, or
//!   for [`Request::LiveFrames`] the frames' values as little-endian `f32`;
//! - worker → page: `{id, reply: <Reply JSON>, times?, estimates?}`, any number of
//!   [`Reply::Progress`] before the last reply of a request. Its texts are [`Message`]s, which
//!   the page words in its language of the moment: the worker holds no catalogue;
//! - or, when the worker's wasm instance trapped (a Rust panic, which wasm32 cannot unwind) and can
//!   no longer run Rust: `{id, crashed: <message>}`, written by `worker.js` itself, after which
//!   the worker closes and the page starts a fresh one.

use handscope_locale::{Localize, Message};
use serde::{Deserialize, Serialize};

use crate::metrics::Scores;
use crate::stream::StreamKind;

/// What the page asks of the worker. The file's bytes travel beside it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Request {
    /// Load the ONNX model in the bytes for the estimates that follow. The model file's bytes
    /// come first, then each of `weights` in order ([`split_weights`]).
    LoadModel {
        /// The files beside the model that hold weights it keeps outside itself (PyTorch's
        /// `model.onnx.data`); none for a self-contained file.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        weights: Vec<WeightsFile>,
    },
    /// Run the loaded model over the recording in the bytes; `name` says its format
    /// ([`crate::format::named::RecordingFormat::of_name`]).
    Estimate {
        /// The recording's file name, or `folder/` for a folder of per-stream CSV files.
        name: String,
    },
    /// Start a live run of the loaded model from its zero state, replacing any earlier one.
    LiveStart,
    /// Run the live model over the frames in the bytes: [`crate::live::FrameBuilder::WIDTH`]
    /// values per frame, as `crate::live::frames` builds them.
    LiveFrames {
        /// The first frame's index on the live frame clock, echoed in the reply.
        first_idx: usize,
    },
}

/// A file of model weights sent with its model: its name, which the model's tensors give, and its
/// size in the request's bytes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct WeightsFile {
    /// The file's name, e.g. `model.onnx.data`.
    pub name: String,
    /// Its bytes' count.
    pub n_bytes: usize,
}

/// The bytes of a [`Request::LoadModel`]: `model` followed by each weights file's bytes.
pub fn weights_to_bytes(
    model: &[u8],
    weights: &[(String, Vec<u8>)],
) -> (Vec<u8>, Vec<WeightsFile>) {
    let mut bytes = model.to_vec();
    let mut files = Vec::with_capacity(weights.len());
    for (name, data) in weights {
        bytes.extend_from_slice(data);
        files.push(WeightsFile {
            name: name.clone(),
            n_bytes: data.len(),
        });
    }
    (bytes, files)
}

/// A weights file's name and bytes.
pub type NamedBytes<'a> = (&'a str, &'a [u8]);

/// The model file's bytes and each weights file's, by name, from a [`Request::LoadModel`]'s
/// bytes; `None` when the sizes do not add up (a bug on one side).
pub fn split_weights<'a>(
    bytes: &'a [u8],
    weights: &'a [WeightsFile],
) -> Option<(&'a [u8], Vec<NamedBytes<'a>>)> {
    let n_weights: usize = weights.iter().map(|file| file.n_bytes).sum();
    let model_len = bytes.len().checked_sub(n_weights)?;
    let (model, mut rest) = bytes.split_at(model_len);
    let mut files = Vec::with_capacity(weights.len());
    for file in weights {
        let (data, after) = rest.split_at(file.n_bytes);
        files.push((file.name.as_str(), data));
        rest = after;
    }
    Some((model, files))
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
        summary: Message,
    },
    /// The estimates are in the message's `times` and `estimates` arrays; these are their scores.
    Estimated {
        /// R² and RMSE, over the whole recording and per modality segment.
        scores: ScoreTable,
    },
    /// A live run started: build frames at this rate once these streams have samples.
    LiveStarted {
        /// The model's frame rate.
        rate_hz: f64,
        /// The streams its features come from, in [`crate::live::LIVE_INPUTS`] order.
        needed: Vec<StreamKind>,
    },
    /// The estimates of the frames sent, from `first_idx` on, are in the message's `estimates`
    /// array (NaN for a frame with a gap).
    LiveEstimated {
        /// The first frame's index, as sent.
        first_idx: usize,
    },
    /// The request failed; the message says why.
    Failed {
        /// What went wrong, for the page to show.
        message: Message,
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
pub struct ProtocolError(#[from] serde_json::Error);

impl Localize for ProtocolError {
    fn message(&self) -> Message {
        // serde's own message stays as it is (English): it is for whoever fixes the bug.
        Message::with(
            "error-protocol-unreadable",
            &[("reason", crate::format::args::text(&self.0))],
        )
    }
}

handscope_locale::english_display!(ProtocolError);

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

/// The bytes of a [`Request::LiveFrames`]: each value as little-endian `f32`.
pub fn frames_to_bytes(values: &[f32]) -> Vec<u8> {
    values
        .iter()
        .flat_map(|value| value.to_le_bytes())
        .collect()
}

/// The values in a [`Request::LiveFrames`]'s bytes; trailing bytes short of a value are dropped.
pub fn frames_from_bytes(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

/// The estimates array (`y_o, y_c` interleaved) as pairs; a trailing odd value is dropped.
pub fn estimate_pairs(flat: &[f32]) -> Vec<[f32; 2]> {
    flat.chunks_exact(2)
        .map(|pair| [pair[0], pair[1]])
        .collect()
}

#[cfg(test)]
mod tests {
    use handscope_locale::Locale;

    use super::*;

    #[test]
    fn a_model_and_its_weights_files_travel_as_one_buffer() {
        let weights = vec![
            ("a.data".to_owned(), vec![1, 2]),
            ("b.data".to_owned(), vec![3]),
        ];
        let (bytes, files) = weights_to_bytes(&[9, 9, 9], &weights);
        assert_eq!(bytes, [9, 9, 9, 1, 2, 3]);
        let (model, split) = split_weights(&bytes, &files).unwrap();
        assert_eq!(model, [9, 9, 9]);
        assert_eq!(split, [("a.data", &[1u8, 2][..]), ("b.data", &[3u8][..])]);
        assert_eq!(split_weights(&bytes[..2], &files), None);
    }

    #[test]
    fn requests_round_trip_with_their_kind_named() {
        for (request, json) in [
            (
                Request::LoadModel { weights: vec![] },
                r#"{"kind":"load_model"}"#,
            ),
            (
                Request::LoadModel {
                    weights: vec![WeightsFile {
                        name: "model.onnx.data".into(),
                        n_bytes: 3,
                    }],
                },
                r#"{"kind":"load_model","weights":[{"name":"model.onnx.data","n_bytes":3}]}"#,
            ),
            (
                Request::Estimate {
                    name: "session-b/".into(),
                },
                r#"{"kind":"estimate","name":"session-b/"}"#,
            ),
            (Request::LiveStart, r#"{"kind":"live_start"}"#),
            (
                Request::LiveFrames { first_idx: 250 },
                r#"{"kind":"live_frames","first_idx":250}"#,
            ),
        ] {
            assert_eq!(request.to_json(), json);
            assert_eq!(Request::from_json(json).unwrap(), request);
        }
    }

    #[test]
    fn a_reply_carries_its_text_unworded_and_the_page_words_it() {
        let failed = Reply::Failed {
            message: Message::with(
                "error-worker-folder-lacks-file",
                &[
                    ("error", Message::new("error-worker-no-model").into()),
                    ("folder", "session-b/".into()),
                    ("file", "emg.csv".into()),
                ],
            ),
        };
        let read = Reply::from_json(&failed.to_json()).unwrap();
        assert_eq!(read, failed);
        let Reply::Failed { message } = read else {
            unreachable!("a failure reads back as one")
        };
        let english = message.localize(Locale::En);
        assert!(
            english.contains("session-b/") && english.contains("emg.csv"),
            "{english}"
        );
        assert_ne!(message.localize(Locale::It), english);
    }

    #[test]
    fn a_protocol_error_is_said_in_each_language() {
        let error = Reply::from_json("{").unwrap_err();
        let english = error.to_string();
        assert!(english.starts_with("the model worker's message could not be read ("));
        assert_eq!(english, error.localize(Locale::En));
        assert_ne!(error.localize(Locale::De), english);
    }

    #[test]
    fn scores_round_trip_exactly_and_missing_ones_stay_missing() {
        let scores = ScoreTable {
            whole: [
                Some(Scores {
                    r2: 0.953_123_456_789_012_3,
                    rmse: 0.1 + 0.2,
                    truth_varies: true,
                }),
                None,
            ],
            segments: vec![[
                None,
                Some(Scores {
                    r2: -3.5e-7,
                    rmse: 1e300,
                    truth_varies: false,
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
            truth_varies: true,
        });
        let table = ScoreTable::new([inf, None], vec![[None, inf]]);
        assert_eq!(table, ScoreTable::new([None, None], vec![[None, None]]));
    }

    #[test]
    fn every_reply_round_trips() {
        for reply in [
            Reply::Progress { done: 3, total: 9 },
            Reply::ModelLoaded {
                summary: Message::plain("10 features, 50 Hz, streaming"),
            },
            Reply::Failed {
                message: Message::new("error-worker-no-model"),
            },
            Reply::LiveStarted {
                rate_hz: 50.0,
                needed: vec![StreamKind::Emg, StreamKind::Exo],
            },
            Reply::LiveEstimated { first_idx: 7 },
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
    fn frames_cross_as_bytes_bit_for_bit() {
        let values = [0.0, -1.5, f32::NAN, 3.25, f32::MIN_POSITIVE];
        let back = frames_from_bytes(&frames_to_bytes(&values));
        assert_eq!(
            back.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            values.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!(
            Reply::LiveStarted {
                rate_hz: 50.0,
                needed: vec![StreamKind::Exo]
            }
            .to_json(),
            r#"{"kind":"live_started","rate_hz":50.0,"needed":["exo"]}"#
        );
    }

    #[test]
    fn estimates_pair_up() {
        assert_eq!(
            estimate_pairs(&[1.0, 2.0, 3.0, 4.0, 5.0]),
            vec![[1.0, 2.0], [3.0, 4.0]]
        );
    }
}
