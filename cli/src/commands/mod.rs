//! One module per subcommand: its arguments and its `run`.

pub mod evaluate;
pub mod frames;
pub mod info;
pub mod plot;
pub mod predict;
pub mod simulate;
pub mod train;
