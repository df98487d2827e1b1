//! Deterministic `.fmu` archives (zip): fixed entry order, timestamps and permissions, so two
//! builds from the same binaries are byte-identical.

use std::io::{Cursor, Write};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use super::registry::ModelEntry;
use super::xml::XmlError;

/// Why an archive could not be written.
#[derive(Debug)]
pub struct PackageError(pub String);

impl core::fmt::Display for PackageError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PackageError {}

impl From<zip::result::ZipError> for PackageError {
    fn from(e: zip::result::ZipError) -> Self {
        PackageError(format!("zip: {e}"))
    }
}

impl From<std::io::Error> for PackageError {
    fn from(e: std::io::Error) -> Self {
        PackageError(format!("io: {e}"))
    }
}

impl From<XmlError> for PackageError {
    fn from(e: XmlError) -> Self {
        PackageError(format!("{}", e))
    }
}

/// The paths inside the archive of model `id`, in archive order.
pub fn entry_names(id: &str) -> [String; 4] {
    [
        "modelDescription.xml".to_owned(),
        format!("binaries/linux64/{id}.so"),
        format!("binaries/win64/{id}.dll"),
        "documentation/index.html".to_owned(),
    ]
}

/// The `.fmu` archive of `entry` with the given shared libraries.
pub fn fmu_archive(
    entry: &ModelEntry,
    linux64_so: &[u8],
    win64_dll: &[u8],
) -> Result<Vec<u8>, PackageError> {
    let xml = (entry.model_description)()?;
    let html = (entry.documentation)()?;
    let names = entry_names(entry.model_identifier);
    let contents: [(&str, &[u8], u32); 4] = [
        (&names[0], xml.as_bytes(), 0o644),
        (&names[1], linux64_so, 0o755),
        (&names[2], win64_dll, 0o755),
        (&names[3], html.as_bytes(), 0o644),
    ];
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, data, mode) in contents {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name, options)?;
        zip.write_all(data)?;
    }
    Ok(zip.finish()?.into_inner())
}
