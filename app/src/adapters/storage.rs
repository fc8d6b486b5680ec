//! IndexedDB: the files the page has loaded, kept across reloads on this computer only.
//!
//! One object store, `files`, keyed `recording/<name>`, `model` (the one in use) or
//! `calibrated/<name>` (a patient's calibrated models), each value `{kind, name, patient, date,
//! note, bytes}` with the file's own bytes: the stored form is the file itself, so nothing
//! here is a second on-disk format. A recording being made is stored as it grows, in parts
//! keyed `part/<name>/<seq>` (`{kind: "part", name, patient, part, bytes}`): its parts in order
//! are the file so far (`domain::live::recorder`). Through the `idb` crate (maintained, builds with our pinned
//! wasm-bindgen and web-sys), which turns IndexedDB's request events into futures. A folder of
//! per-stream CSV files has no one file to keep: it is stored as the project's `.hsrec` of what
//! was read from it (`adapters::files::read_folder`).
//!
//! When a write fails, for example because the disk quota is used up (`QuotaExceededError`),
//! the error says so and the caller keeps the file in memory only.

use handscope_locale::{Arg, Locale, Localize, Message};
use idb::{Database, DatabaseEvent as _, Factory, ObjectStore, TransactionMode};
use wasm_bindgen::{JsCast as _, JsValue};
use wasm_bindgen_futures::JsFuture;

/// The database's name in this origin.
pub const DB_NAME: &str = "handscope";
const STORE: &str = "files";

/// A file as stored.
#[derive(Clone, Debug)]
pub struct StoredFile {
    /// `recording`, `model` or `part`.
    pub kind: String,
    /// The file's name.
    pub name: String,
    /// The patient a recording is of (empty for a model).
    pub patient: String,
    /// A recording's session date; where it is not empty, it and `patient` are what the
    /// recording is listed under, whatever its file says (a person gave them on the page).
    pub date: String,
    /// For a part of a recording being made, its number.
    pub part: Option<u32>,
    /// A line kept beside a calibrated model: its validation (empty otherwise).
    pub note: String,
    /// The file's bytes.
    pub bytes: Vec<u8>,
}

impl StoredFile {
    /// The key the file is stored under.
    pub fn key(&self) -> String {
        match self.part {
            Some(seq) => part_key(&self.name, seq),
            None => key(&self.kind, &self.name),
        }
    }
}

/// The key of part `seq` of the recording being made called `name`; the number is padded so
/// that the keys sort in order.
pub fn part_key(name: &str, seq: u32) -> String {
    format!("part/{name}/{seq:08}")
}

/// The key of a file of `kind` called `name`: a page keeps one model, so models share one key.
pub fn key(kind: &str, name: &str) -> String {
    if kind == "model" {
        "model".to_owned()
    } else {
        format!("{kind}/{name}")
    }
}

/// Why IndexedDB could not be used; the page keeps its files in memory then. Said in each
/// language ([`Localize`]); its `Display` is the English text.
#[derive(Clone, Debug)]
pub enum StorageError {
    /// The browser has no IndexedDB or refuses it (private windows, blocked storage): the
    /// browser's words, or the page's own note on why storage is not open.
    Unavailable(Arg),
    /// The database could not be opened.
    NotOpened(String),
    /// The disk quota is used up (`QuotaExceededError`).
    Full(String),
    /// A write failed for another reason.
    WriteFailed(String),
    /// A file's value could not be built for writing.
    NotBuilt,
    /// The write's transaction was aborted, the browser saying no more.
    Aborted,
    /// Reading the stored files failed.
    ReadFailed(String),
}

impl Localize for StorageError {
    fn message(&self) -> Message {
        let with = |id: &str, detail: Arg| Message::with(id, &[("detail", detail)]);
        let text = |detail: &String| Arg::from(detail.as_str());
        match self {
            StorageError::Unavailable(detail) => with("review-storage-unavailable", detail.clone()),
            StorageError::NotOpened(detail) => with("review-storage-not-opened", text(detail)),
            StorageError::Full(detail) => with("review-storage-full", text(detail)),
            StorageError::WriteFailed(detail) => with("review-storage-write-failed", text(detail)),
            StorageError::NotBuilt => with(
                "review-storage-write-failed",
                Message::new("review-storage-not-built").into(),
            ),
            StorageError::Aborted => with(
                "review-storage-write-failed",
                Message::new("review-storage-aborted").into(),
            ),
            StorageError::ReadFailed(detail) => with("review-storage-read-failed", text(detail)),
        }
    }
}

impl std::fmt::Display for StorageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

impl std::error::Error for StorageError {}

/// The page's database.
#[derive(Clone, Debug)]
pub struct Storage {
    db: std::rc::Rc<Database>,
}

impl Storage {
    /// Opens (and on first use creates) the database.
    ///
    /// Errors when the browser has no IndexedDB or refuses it (private windows, blocked storage).
    pub async fn open() -> Result<Storage, StorageError> {
        let unavailable = |error: idb::Error| StorageError::Unavailable(error.to_string().into());
        let factory = Factory::new().map_err(unavailable)?;
        let mut request = factory.open(DB_NAME, Some(1)).map_err(unavailable)?;
        request.on_upgrade_needed(|event| {
            if let Ok(db) = event.database() {
                db.create_object_store(STORE, idb::ObjectStoreParams::new())
                    .ok();
            }
        });
        let db = request
            .await
            .map_err(|error| StorageError::NotOpened(error.to_string()))?;
        Ok(Storage {
            db: std::rc::Rc::new(db),
        })
    }

    /// Closes this connection (every clone's): writes fail from then on, and the database can
    /// be deleted.
    pub fn close(&self) {
        self.db.close();
    }

    /// Stores `file`, replacing one under the same key.
    ///
    /// Errors when the write fails, for example when the disk quota is used up.
    pub async fn put(&self, file: &StoredFile) -> Result<(), StorageError> {
        let value = js_sys::Object::new();
        let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&value, &k.into(), v);
        set("kind", &file.kind.as_str().into())
            .and_then(|_| set("name", &file.name.as_str().into()))
            .and_then(|_| set("note", &file.note.as_str().into()))
            .and_then(|_| set("patient", &file.patient.as_str().into()))
            .and_then(|_| set("date", &file.date.as_str().into()))
            .and_then(|_| match file.part {
                Some(seq) => set("part", &seq.into()),
                None => Ok(true),
            })
            .and_then(|_| {
                set(
                    "bytes",
                    &js_sys::Uint8Array::from(file.bytes.as_slice()).into(),
                )
            })
            .map_err(|_| StorageError::NotBuilt)?;
        self.write(|store| {
            store
                .put(&value, Some(&JsValue::from_str(&file.key())))
                .map(|_| ())
        })
        .await
    }

    /// Deletes the files under `keys`, in one transaction.
    ///
    /// Errors when the transaction fails.
    pub async fn delete(&self, keys: &[String]) -> Result<(), StorageError> {
        self.write(|store| {
            for key in keys {
                store.delete(JsValue::from_str(key))?;
            }
            Ok(())
        })
        .await
    }

    /// Every stored file, in key order.
    ///
    /// Errors when the read fails.
    pub async fn all(&self) -> Result<Vec<StoredFile>, StorageError> {
        let fail = |error: idb::Error| StorageError::ReadFailed(error.to_string());
        let transaction = self
            .db
            .transaction(&[STORE], TransactionMode::ReadOnly)
            .map_err(fail)?;
        let store = transaction.object_store(STORE).map_err(fail)?;
        let values = store
            .get_all(None, None)
            .map_err(fail)?
            .await
            .map_err(fail)?;
        Ok(values.iter().filter_map(stored_file).collect())
    }

    /// The stored parts of the recording being made called `name`, in order.
    ///
    /// Errors when the read fails.
    pub async fn parts(&self, name: &str) -> Result<Vec<StoredFile>, StorageError> {
        let fail = |error: idb::Error| StorageError::ReadFailed(error.to_string());
        let prefix = format!("part/{name}/");
        let range = idb::KeyRange::bound(
            &JsValue::from_str(&prefix),
            // Above every part number's digits.
            &JsValue::from_str(&format!("{prefix}~")),
            None,
            None,
        )
        .map_err(fail)?;
        let transaction = self
            .db
            .transaction(&[STORE], TransactionMode::ReadOnly)
            .map_err(fail)?;
        let store = transaction.object_store(STORE).map_err(fail)?;
        let values = store
            .get_all(Some(idb::Query::KeyRange(range)), None)
            .map_err(fail)?
            .await
            .map_err(fail)?;
        // A recording whose name continues this one's with a `/` shares the key prefix.
        Ok(values
            .iter()
            .filter_map(stored_file)
            .filter(|file| file.name == name && file.part.is_some())
            .collect())
    }

    /// Runs `ops` in one read-write transaction and waits until it is committed.
    ///
    /// Errors when it fails, naming a full disk (`QuotaExceededError`, thrown by `put` or
    /// reported when the transaction aborts) as such.
    async fn write(
        &self,
        ops: impl FnOnce(&ObjectStore) -> Result<(), idb::Error>,
    ) -> Result<(), StorageError> {
        let transaction = self
            .db
            .transaction(&[STORE], TransactionMode::ReadWrite)
            .map_err(|error| write_failed(&error))?;
        let store = transaction
            .object_store(STORE)
            .map_err(|error| write_failed(&error))?;
        // The browser's transaction itself: after an abort its `error` says why. Its end is
        // awaited through a promise that the browser settles directly, so no Rust callback is
        // left behind for an event that comes after the one awaited.
        let raw: web_sys::IdbTransaction = store.transaction().into();
        let done = js_sys::Promise::new(&mut |resolve, reject| {
            raw.set_oncomplete(Some(&resolve));
            raw.set_onabort(Some(&reject));
        });
        if let Err(error) = ops(&store) {
            // Keep nothing of a half-done write, and settle the promise before returning.
            raw.abort().ok();
            JsFuture::from(done).await.ok();
            return Err(write_failed(&error));
        }
        match JsFuture::from(done).await {
            Ok(_) => Ok(()),
            Err(_) => Err(match raw.error() {
                Some(exception) => describe(&exception.name(), &exception.message()),
                None => StorageError::Aborted,
            }),
        }
    }
}

/// What went wrong with a write, in the page's words.
fn write_failed(error: &idb::Error) -> StorageError {
    let value = match error {
        idb::Error::DomException(exception) => Some(JsValue::from(exception)),
        idb::Error::AddFailed(value)
        | idb::Error::UpdateFailed(value)
        | idb::Error::DeleteFailed(value)
        | idb::Error::TransactionOpenFailed(value)
        | idb::Error::ObjectStoreNotFound(value) => Some(value.clone()),
        _ => None,
    };
    match value.and_then(|value| value.dyn_into::<web_sys::DomException>().ok()) {
        Some(exception) => describe(&exception.name(), &exception.message()),
        None => StorageError::WriteFailed(error.to_string()),
    }
}

/// A browser exception from a write: a used-up quota is named as a full IndexedDB.
fn describe(name: &str, message: &str) -> StorageError {
    if name == "QuotaExceededError" {
        StorageError::Full(message.to_owned())
    } else {
        StorageError::WriteFailed(format!("{name}: {message}"))
    }
}

fn stored_file(value: &JsValue) -> Option<StoredFile> {
    let get = |key: &str| js_sys::Reflect::get(value, &key.into()).ok();
    Some(StoredFile {
        kind: get("kind")?.as_string()?,
        name: get("name")?.as_string()?,
        patient: get("patient")?.as_string().unwrap_or_default(),
        date: get("date")?.as_string().unwrap_or_default(),
        part: get("part")?.as_f64().map(|seq| seq as u32),
        note: get("note")?.as_string().unwrap_or_default(),
        bytes: js_sys::Uint8Array::new(&get("bytes")?).to_vec(),
    })
}
