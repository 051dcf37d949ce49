//! The generic FMI 2.0 Co-Simulation layer shared by every FMU of the project.
