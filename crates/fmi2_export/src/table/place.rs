//! Where a stored value lives in the model data: a [`Place`] (one value) or an
//! [`ElementPlace`] (each element of an array), each written once as a path by
//! [`place!`](crate::place!) or [`element_place!`](crate::element_place!), which make the read
//! and the write closure from it.

use std::sync::Arc;

/// Reads a value from the model data.
pub(crate) type Reader<D, T> = Arc<dyn Fn(&D) -> T + Send + Sync>;
/// The place of a value in the model data.
pub(crate) type Writer<D, T> = Arc<dyn Fn(&mut D) -> &mut T + Send + Sync>;

/// A value the model holds as set: read and written in place. Made with [`place!`](crate::place!) (or
/// [`crate::element_place!`] for arrays), which writes the path once for both closures.
pub struct Place<D, T> {
    pub(crate) read: Reader<D, T>,
    pub(crate) write: Writer<D, T>,
}

impl<D, T> Clone for Place<D, T> {
    fn clone(&self) -> Self {
        Place { read: Arc::clone(&self.read), write: Arc::clone(&self.write) }
    }
}

impl<D, T> Place<D, T> {
    /// `read` and `write` must reach the same value (use [`place!`](crate::place!)).
    pub fn new(
        read: impl Fn(&D) -> T + Send + Sync + 'static,
        write: impl Fn(&mut D) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        Place { read: Arc::new(read), write: Arc::new(write) }
    }
}

/// The places of an array's elements: `read(data, i)` and `write(data, i)` for each index
/// `i` (from 0) of the array; how many there are is the declaration's (`.elements(n)`).
pub struct ElementPlace<D, T> {
    read: ElementReader<D, T>,
    write: ElementWriter<D, T>,
}

type ElementReader<D, T> = Arc<dyn Fn(&D, usize) -> T + Send + Sync>;
type ElementWriter<D, T> = Arc<dyn Fn(&mut D, usize) -> &mut T + Send + Sync>;

impl<D: 'static, T: 'static> ElementPlace<D, T> {
    /// `read` and `write` must reach the same value (use [`crate::element_place!`]).
    pub fn new(
        read: impl Fn(&D, usize) -> T + Send + Sync + 'static,
        write: impl Fn(&mut D, usize) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        ElementPlace { read: Arc::new(read), write: Arc::new(write) }
    }

    /// The place of element `i` (its index, from 0).
    pub(crate) fn at(&self, i: usize) -> Place<D, T> {
        let (read, write) = (Arc::clone(&self.read), Arc::clone(&self.write));
        Place { read: Arc::new(move |d: &D| read(d, i)), write: Arc::new(move |d: &mut D| write(d, i)) }
    }
}

/// A [`Place`] from one path: `place!(|m: Model| m.inputs.torque)` reads `m.inputs.torque`
/// and writes `&mut m.inputs.torque`. The read is a clone: a copy for the numeric types, a
/// copy of the text for a String.
#[macro_export]
macro_rules! place {
    (|$m:ident : $model:ty| $($path:tt)+) => {
        $crate::table::Place::new(
            move |$m: &$model| ::std::clone::Clone::clone(&$($path)+),
            move |$m: &mut $model| &mut $($path)+,
        )
    };
}

/// An [`ElementPlace`] from one path: `element_place!(|m: Model, i| m.inputs.torque[i])` reads
/// `m.inputs.torque[i]` and writes `&mut m.inputs.torque[i]` for the index `i` (from 0); the
/// read is a clone, as [`place!`](crate::place!)'s.
#[macro_export]
macro_rules! element_place {
    (|$m:ident : $model:ty, $i:ident| $($path:tt)+) => {
        $crate::table::ElementPlace::new(
            move |$m: &$model, $i: usize| ::std::clone::Clone::clone(&$($path)+),
            move |$m: &mut $model, $i: usize| &mut $($path)+,
        )
    };
}
