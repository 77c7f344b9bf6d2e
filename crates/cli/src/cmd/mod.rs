//! One module per subcommand (see the note in `main.rs` on adding one).

pub mod bench;
pub mod check;
pub mod connect;
pub mod convert;
pub mod course_out;
pub mod drive;
pub mod generate;
pub mod replay;
pub mod run;
pub mod score;
pub mod serve;
