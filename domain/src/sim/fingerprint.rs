//! A fingerprint of a recording's streams, to check that two builds simulate the same bytes.
//!
//! FNV-1a over every timestamp's and value's bits, written here (a few lines) rather than taken
//! from a hashing crate because the value must never change between releases or platforms, which
//! `std`'s hashers do not promise.

use super::dataset::SimConfig;
use super::sequence::simulate_sequence;
use crate::recording::{Modality, Recording, Segment};

/// The fingerprint of [`reference_sequence`]: what every build, native or wasm32, must
/// simulate. Any change to the simulator changes it (the tests that assert it print the new one).
pub const REFERENCE_FINGERPRINT: u64 = 0x79ba_5513_d8ae_b6f6;

/// A short reference sequence (the default dataset's first user, 5 s helping then 5 s opposing,
/// seed 7) for checking that a build simulates the same bytes as another: compare its
/// [`fingerprint`] with [`REFERENCE_FINGERPRINT`].
pub fn reference_sequence() -> Recording {
    let config = SimConfig::default();
    let plan = [
        Segment {
            start: 0.0,
            end: 5.0,
            modality: Modality::Helping,
        },
        Segment {
            start: 5.0,
            end: 10.0,
            modality: Modality::Opposing,
        },
    ];
    simulate_sequence(&config.user(0), &config.session(0, 0), &plan, 10.0, 7)
}

/// A 64-bit FNV-1a fingerprint of `recording`'s streams: their kinds, timestamps and values, bit
/// for bit, in stream order. Equal recordings give equal fingerprints on every platform.
pub fn fingerprint(recording: &Recording) -> u64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0100_0000_01b3;
    let mut hash = OFFSET;
    let mut feed = |bytes: &[u8]| {
        for &byte in bytes {
            hash = (hash ^ u64::from(byte)).wrapping_mul(PRIME);
        }
    };
    for (kind, stream) in &recording.streams {
        feed(kind.name().as_bytes());
        for time in stream.times() {
            feed(&time.to_bits().to_le_bytes());
        }
        for value in stream.values() {
            feed(&value.to_bits().to_le_bytes());
        }
    }
    hash
}
