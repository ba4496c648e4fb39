//! The FMU states an instance hands out. An FMU-state pointer is only an identity here: the
//! store keeps every state it handed out and looks a pointer up among them, so a stale or
//! foreign pointer is refused, never dereferenced; dropping the store frees what the importer
//! did not.

use super::serial::{self, Interface};
use super::{CallResult, Engine, Fail};
use crate::variables::ModelKind;

/// Owned snapshots of type `S`, identified by their addresses.
#[derive(Debug)]
pub struct Store<S> {
    // Boxed so that a state keeps its address (its identity) when the Vec grows.
    #[allow(clippy::vec_box)]
    saved: Vec<Box<S>>,
}

impl<S> Default for Store<S> {
    fn default() -> Self {
        Store { saved: Vec::new() }
    }
}

impl<S> Store<S> {
    /// The saved state at address `id`, if this store handed it out and it is not freed.
    pub fn get(&self, id: usize) -> CallResult<&S> {
        self.saved
            .iter()
            .find(|b| address::<S>(b) == id)
            .map(|b| &**b)
            .ok_or_else(|| not_ours(id))
    }

    /// Keeps `s` in the existing state `id` (which must be one of ours) or as a new state;
    /// returns its address.
    pub fn put(&mut self, s: S, id: Option<usize>) -> CallResult<usize> {
        let Some(id) = id else {
            let b = Box::new(s);
            let id = address::<S>(&b);
            self.saved.push(b);
            return Ok(id);
        };
        let slot = self
            .saved
            .iter_mut()
            .find(|b| address::<S>(b) == id)
            .ok_or_else(|| not_ours(id))?;
        **slot = s;
        Ok(id)
    }

    /// Frees state `id`.
    pub fn free(&mut self, id: usize) -> CallResult {
        let before = self.saved.len();
        self.saved.retain(|b| address::<S>(b) != id);
        if self.saved.len() == before {
            return Err(not_ours(id));
        }
        Ok(())
    }
}

fn not_ours(id: usize) -> Fail {
    Fail::error(format!(
        "FMU state {id:#x} is not an FMU state of this instance (or was freed)"
    ))
}

/// The address of a saved state: its identity as an FMU-state pointer.
fn address<S>(b: &S) -> usize {
    b as *const S as usize
}

/// A saved FMU state: the layer's state machine and the core.
#[derive(Clone, Debug)]
pub struct Snapshot<S> {
    pub state: S,
    pub core: Engine,
}

/// How a layer tells its serialized states apart and writes its state machine: the interface
/// byte, the model's GUID or token, and the state's byte both ways.
pub struct Framing<'a, S> {
    pub interface: Interface,
    pub token: &'a str,
    pub to_byte: fn(S) -> u8,
    pub from_byte: fn(u8) -> Option<S>,
}

impl<S: Copy> Store<Snapshot<S>> {
    /// Saves `state` and a copy of `core` into the existing state `id` or a new one.
    pub fn save(&mut self, state: S, core: &Engine, id: Option<usize>) -> CallResult<usize> {
        let core = core.clone();
        self.put(Snapshot { state, core }, id)
    }

    /// The state machine and core saved as `id`.
    pub fn restore(&self, id: usize) -> CallResult<(S, Engine)> {
        let s = self.get(id)?;
        Ok((s.state, s.core.clone()))
    }

    /// The serialized bytes of state `id`.
    pub fn serialize(&self, id: usize, f: &Framing<S>) -> CallResult<Vec<u8>> {
        let s = self.get(id)?;
        Ok(serial::serialize(f.interface, f.token, &|e| {
            e.u8((f.to_byte)(s.state));
            s.core.encode(e);
        }))
    }

    /// Reads `bytes` into the existing state `id` or a new one: identity, length and checksum
    /// first, then every value.
    pub fn deserialize(
        &mut self,
        kind: ModelKind,
        bytes: &[u8],
        f: &Framing<S>,
        id: Option<usize>,
    ) -> CallResult<usize> {
        let s = serial::deserialize(f.interface, f.token, kind.identifier(), bytes, &|d| {
            let b = d.u8()?;
            let state = (f.from_byte)(b).ok_or_else(|| format!("bad instance state {b}"))?;
            Ok(Snapshot {
                state,
                core: Engine::decode(kind, d)?,
            })
        })
        .map_err(|e| Fail::error(format!("the serialized FMU state is not usable: {e}")))?;
        self.put(s, id)
    }
}
