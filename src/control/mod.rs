//! Control laws, free of any FFI.
