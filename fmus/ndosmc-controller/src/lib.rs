//! `NdoSmcController.so`: the `fmi2*` functions of the NDOSMC controller FMU.

ndosmc::export_fmi2!(ndosmc::models::ControllerFmu);
