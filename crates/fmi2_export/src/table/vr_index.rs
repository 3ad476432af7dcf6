//! The row of each value reference: one load for every value of every `fmi2Get*`/`fmi2Set*`.

/// Where the row of each value reference is. Every value of every `fmi2Get*`/`fmi2Set*`
/// is looked up, so a lookup is one load for the value references below
/// [`VrIndex::DENSE`]: a binary search over the robot's 250 rows was a dependent chain of
/// eight loads, about as long as reading the value it found. Value references from
/// `DENSE` on (allowed, but no model here uses them) are found by binary search.
#[derive(Default)]
pub(crate) struct VrIndex {
    /// `dense[vr]`: the row of `vr`, or [`VrIndex::NONE`].
    dense: Vec<u32>,
    /// `(vr, row)` of the value references from `DENSE` on, sorted by value reference.
    sparse: Vec<(u32, usize)>,
}

impl VrIndex {
    pub(crate) const DENSE: u32 = 1 << 16;
    const NONE: u32 = u32::MAX;

    pub(crate) fn get(&self, vr: u32) -> Option<usize> {
        if vr < Self::DENSE {
            self.dense.get(vr as usize).filter(|&&k| k != Self::NONE).map(|&k| k as usize)
        } else {
            self.sparse.binary_search_by_key(&vr, |&(v, _)| v).ok().map(|i| self.sparse[i].1)
        }
    }

    /// `vr` is at `row`; `Err` with the row that has it already.
    pub(crate) fn insert(&mut self, vr: u32, row: usize) -> Result<(), usize> {
        if let Some(k) = self.get(vr) {
            return Err(k);
        }
        if vr < Self::DENSE {
            let at = vr as usize;
            if self.dense.len() <= at {
                self.dense.resize(at + 1, Self::NONE);
            }
            self.dense[at] = u32::try_from(row).expect("fewer than 2^32 rows");
        } else {
            let at = self.sparse.partition_point(|&(v, _)| v < vr);
            self.sparse.insert(at, (vr, row));
        }
        Ok(())
    }

    /// The rows by value reference.
    pub(crate) fn rows(&self) -> impl Iterator<Item = usize> + '_ {
        let dense = self.dense.iter().filter(|&&k| k != Self::NONE).map(|&k| k as usize);
        dense.chain(self.sparse.iter().map(|&(_, k)| k))
    }
}
