//! One model's entry in the registry of exported models (`registry`): what the glue, the XML
//! generator and the packager need to know about it. The registry and the test models build on it.

use super::instance::{ModelSlave, Slave};
use super::model::Model;
#[cfg(feature = "tools")]
use super::{doc, xml, xml3};

/// Everything the glue, the XML generator and the packager need to know about one model.
pub struct ModelEntry {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub(crate) new_slave: fn() -> Box<dyn Slave>,
    /// Generates `modelDescription.xml`.
    #[cfg(feature = "tools")]
    pub model_description: fn() -> Result<String, xml::XmlError>,
    /// Generates the FMI 3.0 `modelDescription.xml`.
    #[cfg(feature = "tools")]
    pub model_description3: fn() -> Result<String, xml::XmlError>,
    /// Generates `documentation/index.html`.
    #[cfg(feature = "tools")]
    pub documentation: fn() -> Result<String, xml::XmlError>,
    /// Generates this model's section of `docs/interface.md`.
    #[cfg(feature = "tools")]
    pub markdown: fn() -> Result<String, xml::XmlError>,
}

impl ModelEntry {
    /// The entry for model `M`.
    pub const fn of<M: Model>() -> ModelEntry {
        ModelEntry {
            model_identifier: M::MODEL_IDENTIFIER,
            guid: M::GUID,
            description: M::DESCRIPTION,
            new_slave: ModelSlave::<M>::boxed,
            #[cfg(feature = "tools")]
            model_description: xml::model_description::<M>,
            #[cfg(feature = "tools")]
            model_description3: xml3::model_description3::<M>,
            #[cfg(feature = "tools")]
            documentation: doc::documentation::<M>,
            #[cfg(feature = "tools")]
            markdown: doc::markdown::<M>,
        }
    }
}
