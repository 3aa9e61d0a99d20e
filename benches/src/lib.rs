//! Shared code of the leadplan benchmarks: the reproduction of the paper's figures
//! ([`figures`]), the CI regression gate ([`gate`]), where a solve's work went
//! ([`breakdown`]), the single-mode parity problems
//! ([`single_mode`]), and their helpers. The binary `leadplan-bench` and the bench targets
//! are thin fronts over these modules.

pub mod breakdown;
pub mod experience;
pub mod figures;
pub mod gate;
pub mod machine;
pub mod profile;
pub mod scenes;
pub mod single_mode;
pub mod toy;
