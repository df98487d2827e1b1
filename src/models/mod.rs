//! The shipped models: controller, plant and scenario source. Each wraps the `quadcore` types
//! (which know nothing of FMI) and declares its FMI variables once, in a table built by
//! [`table::Table`].

#[macro_use]
pub mod table;
pub mod controller;
#[cfg(feature = "bench-models")]
pub mod passthrough;
pub mod plant;
pub mod scenario;

pub use controller::Controller;
pub use plant::Plant;
pub use scenario::Scenario;

use crate::fmi::model::ModelError;
use quadcore::ParamError;

/// The core's typed error as the glue reports it (names the variable and the rule).
pub(crate) fn model_error(e: ParamError) -> ModelError {
    ModelError {
        variable: None,
        message: e.to_string(),
    }
}
