//! Files the user picks or drops: their bytes, their paths under a picked folder, and recordings
//! read from them by extension or, for a folder of per-stream CSV files, by the files' names.

use handscope_domain::format::csv::{CsvDir, DirFile, PathFacts, read_csv_dir};
use handscope_domain::format::named::RecordingFormat;
use handscope_domain::format::native::write_recording;
use handscope_locale::{Arg, Locale, Localize, Message};
use wasm_bindgen::JsCast as _;
use wasm_bindgen_futures::JsFuture;

/// Why a file's bytes could not be had. Said in each language ([`Localize`]); its `Display` is
/// the English text.
#[derive(Clone, Debug)]
pub enum FileError {
    /// The browser could not read a picked or dropped file.
    Unreadable(String),
    /// A file bundled with the app could not be fetched from its origin.
    FetchFailed {
        /// The file's path on the origin.
        path: String,
        /// The browser's message.
        detail: String,
    },
    /// The origin answered a bundled file's request with an error status.
    FetchRefused {
        /// The file's path on the origin.
        path: String,
        /// The HTTP status it answered.
        status: u16,
    },
    /// A folder's recording could not be kept in the project's format.
    NotKept(String),
}

impl Localize for FileError {
    fn message(&self) -> Message {
        match self {
            FileError::Unreadable(detail) => Message::with(
                "review-file-unreadable",
                &[
                    ("detail", Arg::from(detail.as_str())),
                    (
                        "folder",
                        Arg::from(Message::new("review-drop-choose-folder")),
                    ),
                ],
            ),
            FileError::FetchFailed { path, detail } => Message::with(
                "review-file-fetch-failed",
                &[
                    ("path", Arg::from(path.as_str())),
                    ("detail", Arg::from(detail.as_str())),
                ],
            ),
            FileError::FetchRefused { path, status } => Message::with(
                "review-file-fetch-refused",
                &[
                    ("path", Arg::from(path.as_str())),
                    ("status", Arg::from(status.to_string())),
                ],
            ),
            FileError::NotKept(detail) => Message::with(
                "review-file-not-kept",
                &[("detail", Arg::from(detail.as_str()))],
            ),
        }
    }
}

impl std::fmt::Display for FileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

impl std::error::Error for FileError {}

/// What a file is, from its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A recording in one of the formats the domain reads.
    Recording,
    /// An ONNX model.
    Model,
    /// Weights an ONNX model keeps in a file of their own (`model.onnx.data`).
    Weights,
}

/// The kind of file `name` names; `None` for an extension the page does not read. A name ending
/// in `/` is a folder of per-stream CSV files, kept as a recording in the project's format.
pub fn kind_of(name: &str) -> Option<FileKind> {
    if RecordingFormat::of_name(name).is_some() {
        Some(FileKind::Recording)
    } else if name.to_ascii_lowercase().ends_with(".onnx") {
        Some(FileKind::Model)
    } else if name.to_ascii_lowercase().ends_with(".data") {
        Some(FileKind::Weights)
    } else {
        None
    }
}

/// Reads a folder's per-stream CSV files with the domain's directory reader, takes the patient,
/// date and session its `session.csv` leaves out from the folder's `path` where that has the
/// shape `<patient>/<date or day>/<sequence>` (as the CLI does), and encodes what was read in the
/// project's format: the bytes the worker runs the model over and storage keeps.
///
/// Errors when the recording cannot be encoded (it holds more than the format allows).
pub fn read_folder(
    path: &str,
    files: &[(DirFile, Vec<u8>)],
) -> Result<(CsvDir, Vec<u8>), FileError> {
    let mut dir = read_csv_dir(files.iter().map(|(file, bytes)| (*file, bytes.as_slice())));
    if let Some(facts) = PathFacts::of(path) {
        facts.fill(&mut dir.imported.recording.metadata);
    }
    let bytes = write_recording(&dir.imported.recording, Vec::new())
        .map_err(|error| FileError::NotKept(error.to_string()))?;
    Ok((dir, bytes))
}

/// A file the user picked or dropped, not read yet: the page passes it around and reads it with
/// [`PickedFile::bytes`] (the browser's `File` stays in this adapter).
#[derive(Clone, Debug)]
pub struct PickedFile(web_sys::File);

impl PickedFile {
    /// The file's name, without its folder.
    pub fn name(&self) -> String {
        self.0.name()
    }

    /// Where the file is under the folder the user picked (`webkitRelativePath`, e.g.
    /// `session-b/exo.csv`), or its bare name for a file picked or dropped on its own.
    pub fn path(&self) -> String {
        js_sys::Reflect::get(&self.0, &"webkitRelativePath".into())
            .ok()
            .and_then(|path| path.as_string())
            .filter(|path| !path.is_empty())
            .unwrap_or_else(|| self.0.name())
    }

    /// The file's bytes.
    ///
    /// Errors with the browser's message when the file cannot be read (it went away, or access
    /// was denied).
    pub async fn bytes(&self) -> Result<Vec<u8>, FileError> {
        let buffer = JsFuture::from(self.0.array_buffer())
            .await
            .map_err(|error| FileError::Unreadable(format!("{error:?}")))?;
        Ok(js_sys::Uint8Array::new(&buffer).to_vec())
    }
}

/// The files of a `FileList`, in order.
fn files_of(list: Option<web_sys::FileList>) -> Vec<PickedFile> {
    let Some(list) = list else {
        return Vec::new();
    };
    (0..list.length())
        .filter_map(|idx| list.item(idx))
        .map(PickedFile)
        .collect()
}

/// The `<input type=file>` a change `event` happened on.
fn input_of(event: &leptos::ev::Event) -> Option<web_sys::HtmlInputElement> {
    event
        .target()
        .and_then(|target| target.dyn_into::<web_sys::HtmlInputElement>().ok())
}

/// The files a drop `event` carries, in order.
pub fn dropped(event: &leptos::ev::DragEvent) -> Vec<PickedFile> {
    files_of(event.data_transfer().and_then(|data| data.files()))
}

/// The files an `<input type=file>`'s change `event` picked, in order. The input is emptied, so
/// that picking the same file again is a change too.
pub fn picked(event: &leptos::ev::Event) -> Vec<PickedFile> {
    let Some(input) = input_of(event) else {
        return Vec::new();
    };
    let files = files_of(input.files());
    input.set_value("");
    files
}

/// The first file an `<input type=file>`'s change `event` picked, with its name and bytes.
///
/// Errors when it cannot be read; `None` when nothing was picked.
pub async fn first_picked(
    event: leptos::ev::Event,
) -> Option<(String, Result<Vec<u8>, FileError>)> {
    let file = files_of(input_of(&event)?.files()).into_iter().next()?;
    Some((file.name(), file.bytes().await))
}

/// Fetches a file bundled with the app, such as the demo model, from the app's own origin.
///
/// Errors when the request fails or answers with an error status.
pub async fn fetch_bundled(path: &str) -> Result<Vec<u8>, FileError> {
    let failed = |detail: String| FileError::FetchFailed {
        path: path.to_owned(),
        detail,
    };
    let window = web_sys::window().ok_or_else(|| failed("no window".to_owned()))?;
    let response = JsFuture::from(window.fetch_with_str(path))
        .await
        .map_err(|error| failed(format!("{error:?}")))?;
    let response: web_sys::Response = response.unchecked_into();
    if !response.ok() {
        return Err(FileError::FetchRefused {
            path: path.to_owned(),
            status: response.status(),
        });
    }
    let buffer = response
        .array_buffer()
        .map_err(|error| failed(format!("{error:?}")))?;
    let buffer = JsFuture::from(buffer)
        .await
        .map_err(|error| failed(format!("{error:?}")))?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}

/// Offers `text` as a CSV download called `name`, made in the page (nothing is sent anywhere).
pub fn download_text(name: &str, text: &str) {
    download(name, &js_sys::Array::of1(&text.into()), "text/csv");
}

/// Offers `bytes` as a download called `name`, made in the page.
pub fn download_bytes(name: &str, bytes: &[u8]) {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    download(name, &parts, "application/octet-stream");
}

fn download(name: &str, parts: &js_sys::Array, mime: &str) {
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let Ok(blob) = web_sys::Blob::new_with_buffer_source_sequence_and_options(parts, &options)
    else {
        return;
    };
    let Ok(url) = web_sys::Url::create_object_url_with_blob(&blob) else {
        return;
    };
    let anchor = web_sys::window()
        .and_then(|window| window.document())
        .and_then(|document| document.create_element("a").ok())
        .and_then(|element| element.dyn_into::<web_sys::HtmlAnchorElement>().ok());
    if let Some(anchor) = anchor {
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.click();
    }
    web_sys::Url::revoke_object_url(&url).ok();
}
