//! Deterministic `.fmu` archives (zip): fixed entry order, timestamps and permissions, so two
//! builds from the same binaries are byte-identical.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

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

/// The paths inside the archive of model `id`, in archive order; the win64 binary only with
/// `win64`.
pub fn entry_names(id: &str, win64: bool) -> Vec<String> {
    let mut names = vec![
        "modelDescription.xml".to_owned(),
        format!("binaries/linux64/{id}.so"),
    ];
    if win64 {
        names.push(format!("binaries/win64/{id}.dll"));
    }
    names.push("documentation/index.html".to_owned());
    names
}

/// Reads the linux64 library at `linux64_so`, writes `<out_dir>/<modelIdentifier>.fmu` (linux64
/// only; see [`fmu_archive`]) and returns its path: the whole packager of a one-model library.
pub fn write_linux64_fmu(
    entry: &ModelEntry,
    linux64_so: &Path,
    out_dir: &Path,
) -> Result<PathBuf, PackageError> {
    let bytes = std::fs::read(linux64_so).map_err(io_at(linux64_so))?;
    let fmu = fmu_archive(entry, &bytes, None)?;
    std::fs::create_dir_all(out_dir).map_err(io_at(out_dir))?;
    let path = out_dir.join(format!("{}.fmu", entry.model_identifier));
    std::fs::write(&path, fmu).map_err(io_at(&path))?;
    Ok(path)
}

/// An I/O error, naming the path.
fn io_at(p: &Path) -> impl Fn(std::io::Error) -> PackageError + '_ {
    move |e| PackageError(format!("{}: {e}", p.display()))
}

/// The `.fmu` archive of `entry` with the given shared libraries: linux64 always, win64 when
/// built (a machine without the mingw-w64 cross toolchain packages linux64 only; an FMU need
/// not carry every platform, FMI 2.0 section 2.3).
pub fn fmu_archive(
    entry: &ModelEntry,
    linux64_so: &[u8],
    win64_dll: Option<&[u8]>,
) -> Result<Vec<u8>, PackageError> {
    let xml = (entry.model_description)()?;
    let html = (entry.documentation)()?;
    let names = entry_names(entry.model_identifier, win64_dll.is_some());
    let mut data: Vec<(&[u8], u32)> = vec![(xml.as_bytes(), 0o644), (linux64_so, 0o755)];
    if let Some(dll) = win64_dll {
        data.push((dll, 0o755));
    }
    data.push((html.as_bytes(), 0o644));
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, (bytes, mode)) in names.iter().zip(data) {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name.as_str(), options)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish()?.into_inner())
}
