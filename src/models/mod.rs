//! The FMU models: a table of variables per model and the glue to the plain-Rust code.
