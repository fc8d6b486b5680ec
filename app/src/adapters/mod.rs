//! The browser's APIs, one file each: only these modules import the web-sys types they use
//! (STYLE §9).

pub mod files;
pub mod storage;
pub mod worker;
