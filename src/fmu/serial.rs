//! The serialized FMU state: a versioned, self-checking byte format.
//!
//! Layout (little endian): magic `RPFMUSTA` | format version u32 | interface u8 ([`Interface`]:
//! the standard and the interface type) | token length u8 | token (the GUID or instantiation
//! token) | payload length u64 | payload | FNV-1a 64 checksum of everything before it. A state
//! of another model, another standard or interface, another version of the interface, or with
//! a flipped bit is refused before any value is used.

use crate::model::codec::{Dec, Enc};

const MAGIC: &[u8; 8] = b"RPFMUSTA";
/// Bumped whenever the payload's layout changes.
pub const FORMAT_VERSION: u32 = 10;

/// Which standard and interface type a state belongs to (its byte in the header).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    Fmi2CoSimulation = 0,
    Fmi2ModelExchange = 1,
    Fmi3CoSimulation = 2,
    Fmi3ModelExchange = 3,
}

fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Frames the payload that `write` produces for a state of `interface` of the model whose
/// GUID or instantiation token is `token`.
pub fn serialize(interface: Interface, token: &str, write: &dyn Fn(&mut Enc)) -> Vec<u8> {
    let mut payload = Enc::default();
    write(&mut payload);
    let g = token;
    let mut out = Vec::with_capacity(payload.0.len() + 80);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.push(interface as u8);
    out.push(g.len() as u8);
    out.extend_from_slice(g.as_bytes());
    out.extend_from_slice(&(payload.0.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload.0);
    let sum = fnv1a_64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Checks the frame of `bytes` for `interface` and `token` (of the model `identifier`), then
/// hands the payload to `read`, which must use all of it.
pub fn deserialize<T>(
    interface: Interface,
    token: &str,
    identifier: &str,
    bytes: &[u8],
    read: &dyn Fn(&mut Dec) -> Result<T, String>,
) -> Result<T, String> {
    if bytes.len() < MAGIC.len() + 4 + 2 + 8 + 8 {
        return Err(format!(
            "{} bytes are too few for an FMU state",
            bytes.len()
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("not an FMU state of this library (bad magic)".to_string());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let stored = u64::from_le_bytes(sum.try_into().map_err(|_| "internal: checksum slice")?);
    if fnv1a_64(body) != stored {
        return Err("checksum mismatch: the bytes are corrupted or truncated".to_string());
    }
    let version = u32::from_le_bytes(
        body[8..12]
            .try_into()
            .map_err(|_| "internal: version slice")?,
    );
    if version != FORMAT_VERSION {
        return Err(format!(
            "format version {version}, this library reads version {FORMAT_VERSION}"
        ));
    }
    if body[12] > Interface::Fmi3ModelExchange as u8 {
        return Err(format!("bad interface byte {}", body[12]));
    }
    if body[12] != interface as u8 {
        return Err(format!(
            "a state of the other interface (model exchange versus co-simulation, FMI 2.0 \
             versus 3.0): byte {}, this instance is {interface:?}",
            body[12]
        ));
    }
    let glen = usize::from(body[13]);
    let g = body.get(14..14 + glen).ok_or("truncated GUID")?;
    if g != token.as_bytes() {
        return Err(format!(
            "the state belongs to model {}, not to {identifier} {token}",
            String::from_utf8_lossy(g),
        ));
    }
    let rest = &body[14 + glen..];
    let len_bytes = rest.get(..8).ok_or("truncated payload length")?;
    let len = u64::from_le_bytes(len_bytes.try_into().map_err(|_| "internal: length slice")?);
    let payload = &rest[8..];
    if payload.len() as u64 != len {
        return Err(format!(
            "payload is {} bytes, the header says {len}",
            payload.len()
        ));
    }
    let mut d = Dec::new(payload);
    let value = read(&mut d)?;
    if !d.finished() {
        return Err("payload has trailing bytes".to_string());
    }
    Ok(value)
}
