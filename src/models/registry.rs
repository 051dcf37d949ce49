// The one list of the project's FMUs, read by the library (`crate::models`), by `build.rs`
// (which writes each model description and GUID), and through `crate::models::MODELS` by
// `fmu-pack`, the drift tests and the docs. An entry names the model's module under
// `src/models/`, its type, its declarations file (for `build.rs`) and the cdylib crate
// under `fmus/` that exports it. Adding an FMU is one line here, one model module and one
// crate (see docs/EXTENDING.md). `(test)` marks a model that tests the layer and is not
// shipped in `dist/`.

/// Calls `$callback!` with every FMU of the project.
#[macro_export]
macro_rules! for_each_fmu {
    ($callback:ident) => {
        $callback! {
            quadrotor::QuadrotorFmu = "src/models/quadrotor/variables.rs" in "quadrotor_fmu";
            controller::ControllerFmu = "src/models/controller/variables.rs" in "ndosmc_controller_fmu";
            dahlquist::DahlquistFmu = "src/models/dahlquist/variables.rs" in "dahlquist_fmu" (test);
            ned_quad_x::NedQuadXFmu = "src/models/ned_quad_x/variables.rs" in "ned_quad_x_fmu" (test);
        }
    };
}
