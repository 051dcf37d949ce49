//! Closed-loop simulation of plant and controller in plain Rust, with the same sampling
//! scheme as a co-simulation master.
