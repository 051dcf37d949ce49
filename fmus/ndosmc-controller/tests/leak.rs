//! A long instantiate/free loop through the C ABI, alone in its test binary so that the
//! heap it measures is not touched by other tests running in parallel.

#[path = "../../../tests/common/fmi_harness.rs"]
mod harness;

use harness::{Library, OK};
use ndosmc::fmi::model::Model;
use ndosmc::models::ControllerFmu;

/// Bytes the C heap has handed out and not yet taken back (glibc's `mallinfo2`); the FMU
/// and Rust both allocate there.
fn heap_in_use() -> usize {
    // SAFETY: mallinfo2 only reads the allocator's counters.
    unsafe { libc::mallinfo2() }.uordblks
}

#[test]
fn a_long_instantiate_free_loop_is_stable_and_frees_its_memory() {
    let lib = Library::load("ndosmc_controller_fmu", ControllerFmu::GUID);
    let cycle = |n: usize| {
        for k in 0..n {
            let fmu = lib.instantiate(&format!("loop-{}", k % 10));
            fmu.initialize();
            let (status, mut state) = fmu.get_state();
            assert_eq!(status, OK);
            assert_eq!(fmu.do_step(0.0, 1e-3), OK);
            assert_eq!(fmu.free_state(&mut state), OK);
        }
    };
    cycle(2_000);
    let before = heap_in_use();
    cycle(20_000);
    let growth = heap_in_use().saturating_sub(before);
    // An instance or an FMU state takes hundreds of bytes: a leak of either would leave
    // megabytes behind after 20 000 cycles.
    assert!(growth < 256 * 1024, "the heap grew by {growth} bytes");
}
