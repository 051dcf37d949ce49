//! Plant dynamics, free of any FFI.
