//! The FMU states an instance hands out. An FMU-state pointer is only an identity here: the
//! store keeps every state it handed out and looks a pointer up among them, so a stale or
//! foreign pointer is refused, never dereferenced; dropping the store frees what the importer
//! did not.

use super::{CallResult, Fail};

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
