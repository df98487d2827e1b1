//! The shipped models: controller, plant, scenario source and pose sensor. Each wraps the
//! `quadcore` types (which know nothing of FMI) and declares its FMI variables once, in a table
//! built by [`fmi23_export::table::Table`].

pub mod controller;
pub mod doc;
pub mod plant;
pub mod scenario;
pub mod sensor;

pub use controller::Controller;
pub use plant::Plant;
pub use scenario::Scenario;
pub use sensor::Sensor;

use crate::fmi::model::ModelError;
use quadcore::ParamError;

/// The core's typed error as the glue reports it (names the variable and the rule).
pub(crate) fn model_error(e: ParamError) -> ModelError {
    ModelError {
        variable: None,
        message: e.to_string(),
    }
}
