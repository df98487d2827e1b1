//! The serialized FMU state format (`fmi2SerializeFMUstate`), versioned and checksummed:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `QFMUSTAT` |
//! | 2 | format version, little endian (currently 2) |
//! | 2 | GUID length `n`, little endian |
//! | n | the model's GUID (UTF-8) |
//! | 4 | schema hash of the model's variable table ([`schema_hash`](super::model::schema_hash)) |
//! | 8 | payload length `p`, little endian |
//! | p | payload: the postcard encoding of the model and glue state |
//! | 4 | CRC-32 (IEEE) of all preceding bytes, little endian |

use core::fmt;

/// Magic bytes at the start of every serialized state.
pub const MAGIC: [u8; 8] = *b"QFMUSTAT";
/// Current format version.
pub const VERSION: u16 = 2;

/// Why a buffer is not a valid serialized state of this model.
#[derive(Debug, PartialEq, Eq)]
pub enum SerialError {
    Truncated,
    BadMagic,
    UnsupportedVersion(u16),
    ForeignModel(String),
    ForeignSchema { expected: u32, found: u32 },
    LengthMismatch { declared: u64, actual: usize },
    BadChecksum,
    Payload(String),
}

impl fmt::Display for SerialError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SerialError::Truncated => f.write_str("serialized state is truncated"),
            SerialError::BadMagic => f.write_str("not a serialized FMU state (bad magic bytes)"),
            SerialError::UnsupportedVersion(v) => {
                write!(
                    f,
                    "unsupported serialized state format version {v} (expected {VERSION})"
                )
            }
            SerialError::ForeignModel(g) => {
                write!(f, "serialized state belongs to another model (GUID {g})")
            }
            SerialError::ForeignSchema { expected, found } => write!(
                f,
                "serialized state comes from a build with another variable table (schema hash \
                 {found:08x}, this build {expected:08x})"
            ),
            SerialError::LengthMismatch { declared, actual } => write!(
                f,
                "serialized state length mismatch: header declares {declared} payload bytes, \
                 buffer holds {actual}"
            ),
            SerialError::BadChecksum => f.write_str("serialized state is corrupt (CRC mismatch)"),
            SerialError::Payload(e) => write!(f, "serialized state payload is invalid: {e}"),
        }
    }
}

impl std::error::Error for SerialError {}

/// Frame `payload` for the model with `guid` and variable-table hash `schema`.
pub fn encode(guid: &str, schema: u32, payload: &[u8]) -> Vec<u8> {
    let g = guid.as_bytes();
    let g_len = u16::try_from(g.len()).unwrap_or(u16::MAX);
    let g = &g[..usize::from(g_len)];
    let mut out = Vec::with_capacity(8 + 2 + 2 + g.len() + 4 + 8 + payload.len() + 4);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&g_len.to_le_bytes());
    out.extend_from_slice(g);
    out.extend_from_slice(&schema.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

fn take<'a>(buf: &mut &'a [u8], n: usize) -> Result<&'a [u8], SerialError> {
    if buf.len() < n {
        return Err(SerialError::Truncated);
    }
    let (head, tail) = buf.split_at(n);
    *buf = tail;
    Ok(head)
}

fn array<const N: usize>(buf: &mut &[u8]) -> Result<[u8; N], SerialError> {
    let mut a = [0u8; N];
    a.copy_from_slice(take(buf, N)?);
    Ok(a)
}

/// Check the framing of `buf` for the model with `guid` and variable-table hash `schema`, and
/// return the payload.
pub fn decode<'a>(guid: &str, schema: u32, buf: &'a [u8]) -> Result<&'a [u8], SerialError> {
    let whole = buf;
    let mut rest = buf;
    if array::<8>(&mut rest)? != MAGIC {
        return Err(SerialError::BadMagic);
    }
    let version = u16::from_le_bytes(array(&mut rest)?);
    if version != VERSION {
        return Err(SerialError::UnsupportedVersion(version));
    }
    let g_len = u16::from_le_bytes(array(&mut rest)?);
    let g = take(&mut rest, usize::from(g_len))?;
    let found = u32::from_le_bytes(array(&mut rest)?);
    let p_len = u64::from_le_bytes(array(&mut rest)?);
    let remaining = rest.len();
    if remaining < 4 || (remaining - 4) as u64 != p_len {
        if remaining < 4 || ((remaining - 4) as u64) < p_len {
            return Err(SerialError::Truncated);
        }
        return Err(SerialError::LengthMismatch {
            declared: p_len,
            actual: remaining - 4,
        });
    }
    let (framed, crc) = whole.split_at(whole.len() - 4);
    let mut crc_bytes = [0u8; 4];
    crc_bytes.copy_from_slice(crc);
    if crc32fast::hash(framed) != u32::from_le_bytes(crc_bytes) {
        return Err(SerialError::BadChecksum);
    }
    if g != guid.as_bytes() {
        return Err(SerialError::ForeignModel(
            String::from_utf8_lossy(g).into_owned(),
        ));
    }
    if found != schema {
        return Err(SerialError::ForeignSchema {
            expected: schema,
            found,
        });
    }
    Ok(&rest[..rest.len() - 4])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roundtrip_and_rejections() {
        let buf = encode("{abc}", 7, b"hello");
        assert_eq!(decode("{abc}", 7, &buf), Ok(&b"hello"[..]));
        assert!(matches!(
            decode("{other}", 7, &buf),
            Err(SerialError::ForeignModel(_))
        ));
        assert_eq!(
            decode("{abc}", 8, &buf),
            Err(SerialError::ForeignSchema {
                expected: 8,
                found: 7
            })
        );
        for n in 0..buf.len() {
            assert!(decode("{abc}", 7, &buf[..n]).is_err(), "truncated to {n}");
        }
        for i in 0..buf.len() {
            let mut b = buf.clone();
            b[i] ^= 0x40;
            assert!(decode("{abc}", 7, &b).is_err(), "flipped byte {i}");
        }
    }
}
