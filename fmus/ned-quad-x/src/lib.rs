//! `NedQuadX.so`: the `fmi2*` functions of the third-party test plant, Co-Simulation and
//! Model Exchange.

ndosmc::export_fmi2!(ndosmc::models::NedQuadXFmu, model_exchange);
