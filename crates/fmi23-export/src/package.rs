//! Deterministic `.fmu` archives (zip): fixed entry order, timestamps and permissions, so two
//! builds from the same binaries are byte-identical.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use super::entry::ModelEntry;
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
    fmu_archive_at_revision(entry, linux64_so, win64_dll, None)
}

/// [`fmu_archive`], with the source revision the binaries were built from (a git commit, say)
/// stamped into the archive's `modelDescription.xml` by [`stamp_revision`]. `None` packages the
/// generated XML unchanged.
pub fn fmu_archive_at_revision(
    entry: &ModelEntry,
    linux64_so: &[u8],
    win64_dll: Option<&[u8]>,
    revision: Option<&str>,
) -> Result<Vec<u8>, PackageError> {
    let xml = generated_description(entry.model_description, revision)?;
    let html = (entry.documentation)()?;
    let names = entry_names(entry.model_identifier, win64_dll.is_some());
    let mut data: Vec<(&[u8], u32)> = vec![(xml.as_bytes(), 0o644), (linux64_so, 0o755)];
    if let Some(dll) = win64_dll {
        data.push((dll, 0o755));
    }
    data.push((html.as_bytes(), 0o644));
    zip_files(names.iter().map(String::as_str).zip(data))
}

/// The `modelDescription.xml` that `generate` writes, with `revision` stamped into it
/// ([`stamp_revision`]) when given.
fn generated_description(
    generate: fn() -> Result<String, XmlError>,
    revision: Option<&str>,
) -> Result<String, PackageError> {
    let xml = generate()?;
    match revision {
        Some(rev) => stamp_revision(&xml, rev),
        None => Ok(xml),
    }
}

/// A deterministic zip of `files` (`(name, (bytes, unix mode))`, in archive order): deflate
/// level 6, the zip epoch as every timestamp.
fn zip_files<'a>(
    files: impl IntoIterator<Item = (&'a str, (&'a [u8], u32))>,
) -> Result<Vec<u8>, PackageError> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, (bytes, mode)) in files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name, options)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish()?.into_inner())
}

/// A platform an FMI 3.0 FMU carries a binary for (FMI 3.0 section 2.5.1.1, platform tuples).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Platform3 {
    /// `x86_64-linux`: the shared library `<id>.so`.
    X86_64Linux,
    /// `x86_64-windows`: the DLL `<id>.dll`.
    X86_64Windows,
    /// `aarch64-linux`: the shared library `<id>.so`.
    Aarch64Linux,
}

impl Platform3 {
    /// Every platform, in archive order.
    pub const ALL: [Platform3; 3] = [
        Platform3::X86_64Linux,
        Platform3::X86_64Windows,
        Platform3::Aarch64Linux,
    ];

    /// The platform tuple, the folder under `binaries/`.
    pub fn tuple(self) -> &'static str {
        match self {
            Platform3::X86_64Linux => "x86_64-linux",
            Platform3::X86_64Windows => "x86_64-windows",
            Platform3::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The file name extension of the binary.
    pub fn extension(self) -> &'static str {
        match self {
            Platform3::X86_64Windows => "dll",
            Platform3::X86_64Linux | Platform3::Aarch64Linux => "so",
        }
    }

    /// The binary's path inside the archive of model `id`: `binaries/<tuple>/<id>.<extension>`.
    pub fn binary_path(self, id: &str) -> String {
        format!("binaries/{}/{id}.{}", self.tuple(), self.extension())
    }
}

/// The paths inside the FMI 3.0 archive of model `id` with binaries for `platforms`, in archive
/// order (the binaries in [`Platform3::ALL`] order, whatever the order of `platforms`).
pub fn entry_names3(id: &str, platforms: &[Platform3]) -> Vec<String> {
    let mut names = vec!["modelDescription.xml".to_owned()];
    names.extend(
        Platform3::ALL
            .iter()
            .filter(|p| platforms.contains(p))
            .map(|p| p.binary_path(id)),
    );
    names.push("documentation/index.html".to_owned());
    names
}

/// The FMI 3.0 `.fmu` archive of `entry`: its FMI 3.0 `modelDescription.xml` (with `revision`
/// stamped in, as [`fmu_archive_at_revision`] does), the given binaries (at least one, each
/// platform once; an FMU need not carry every platform) and `documentation/index.html`, in the
/// order of [`entry_names3`]. Deterministic, as [`fmu_archive`].
pub fn fmu3_archive(
    entry: &ModelEntry,
    binaries: &[(Platform3, &[u8])],
    revision: Option<&str>,
) -> Result<Vec<u8>, PackageError> {
    let id = entry.model_identifier;
    if binaries.is_empty() {
        return Err(PackageError(format!(
            "{id}: an FMU needs at least one binary"
        )));
    }
    let mut sorted: Vec<(Platform3, &[u8])> = binaries.to_vec();
    sorted.sort_by_key(|&(p, _)| p);
    if let Some(w) = sorted.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(PackageError(format!(
            "{id}: two binaries for {}",
            w[0].0.tuple()
        )));
    }
    let xml = generated_description(entry.model_description3, revision)?;
    let html = (entry.documentation)()?;
    let mut files: Vec<(String, (&[u8], u32))> =
        vec![("modelDescription.xml".to_owned(), (xml.as_bytes(), 0o644))];
    files.extend(
        sorted
            .iter()
            .map(|&(p, bytes)| (p.binary_path(id), (bytes, 0o755))),
    );
    files.push((
        "documentation/index.html".to_owned(),
        (html.as_bytes(), 0o644),
    ));
    zip_files(files.iter().map(|(n, d)| (n.as_str(), *d)))
}

/// `xml` (a generated `modelDescription.xml`) with `revision` added to the root element's
/// `version` (as semver build metadata: `0.1.0` → `0.1.0+git.<revision>`) and `generationTool`
/// (`quadrotor-fmu 0.1.0` → `quadrotor-fmu 0.1.0 (git <revision>)`) attributes; nothing else
/// changes. The generated XML carries the crate version only, so that it stays the same from
/// commit to commit (a golden file can be checked); the packager stamps the revision into the
/// archive it builds. `revision` must be 1–64 ASCII letters, digits, `-` or `.` (a short hash,
/// `-dirty`), so it needs no XML escaping and is valid build metadata.
pub fn stamp_revision(xml: &str, revision: &str) -> Result<String, PackageError> {
    let valid = !revision.is_empty()
        && revision.len() <= 64
        && revision
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'.');
    if !valid {
        return Err(PackageError(format!(
            "revision {revision:?}: use 1-64 ASCII letters, digits, '-' or '.'"
        )));
    }
    let start = xml
        .find("<fmiModelDescription")
        .ok_or_else(|| PackageError("no <fmiModelDescription> element".to_owned()))?;
    let end = start
        + xml[start..]
            .find('>')
            .ok_or_else(|| PackageError("unterminated <fmiModelDescription>".to_owned()))?;
    let mut root = xml[start..end].to_owned();
    for (attribute, suffix) in [
        (" version=\"", format!("+git.{revision}")),
        (" generationTool=\"", format!(" (git {revision})")),
    ] {
        let at = root
            .find(attribute)
            .ok_or_else(|| PackageError(format!("no{}...\" attribute", attribute)))?
            + attribute.len();
        let close = at
            + root[at..]
                .find('"')
                .ok_or_else(|| PackageError(format!("unterminated{}", attribute)))?;
        root.insert_str(close, &suffix);
    }
    Ok(format!("{}{}{}", &xml[..start], root, &xml[end..]))
}

#[cfg(test)]
mod tests {
    use super::stamp_revision;

    const XML: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription \
        fmiVersion=\"2.0\" author=\"A\" version=\"0.1.0\" generationTool=\"tool 0.1.0\" \
        numberOfEventIndicators=\"0\">\n  <ScalarVariable name=\"v\" version=\"x\"/>\n\
        </fmiModelDescription>\n";

    #[test]
    fn stamp_changes_the_two_root_attributes_only() {
        let out = stamp_revision(XML, "0123abcd4567-dirty").unwrap();
        let expected = XML
            .replace(
                "version=\"0.1.0\"",
                "version=\"0.1.0+git.0123abcd4567-dirty\"",
            )
            .replace(
                "generationTool=\"tool 0.1.0\"",
                "generationTool=\"tool 0.1.0 (git 0123abcd4567-dirty)\"",
            );
        assert_eq!(out, expected);
        // The XML declaration's `version="1.0"`, fmiVersion and a child's attribute are kept.
        assert!(out.starts_with("<?xml version=\"1.0\""));
        assert!(out.contains("fmiVersion=\"2.0\"") && out.contains("name=\"v\" version=\"x\""));
    }

    #[test]
    fn stamp_refuses_what_would_need_escaping_or_is_not_build_metadata() {
        for bad in ["", "a\"b", "a b", "<x>", "rev&", &"a".repeat(65)] {
            assert!(stamp_revision(XML, bad).is_err(), "{bad:?}");
        }
        assert!(stamp_revision("<other/>", "abc").is_err());
    }
}
