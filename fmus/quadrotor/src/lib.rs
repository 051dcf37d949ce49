//! `Quadrotor.so`: the `fmi2*` functions of the Quadrotor plant FMU.

ndosmc::export_fmi2!(ndosmc::models::QuadrotorFmu);
