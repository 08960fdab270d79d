//! What the examples and benches that iterate the tier registry (`phong::registry`) show of
//! each tier, derived from the tier's type, so that none of them names a tier by hand.

use core::any::{TypeId, type_name};
use core::fmt;
use phong::{BlinnPhong, Pow};

/// A tier's short name: its Rust type with the module paths dropped (`Fast`,
/// `NearMirror<Fast>`, `Integer<8>`), for table rows, benchmark ids and picture notes. A
/// default type argument is left out as `core::any::type_name` leaves it out: `NearMirror<Exact>`
/// shows as `NearMirror`, which is how Rust writes it.
///
/// ```
/// use phong::precision::{Fast, NearMirror};
/// assert_eq!(phong_support::tiers::label::<NearMirror<Fast>>().to_string(), "NearMirror<Fast>");
/// ```
#[must_use]
pub fn label<P: Pow>() -> Label {
    Label(type_name::<P>())
}

/// Whether `P` is the tier the lobes use when none is named (`BlinnPhong` is
/// `BlinnPhong<P>`): a comparison of types, not of names.
#[must_use]
pub fn is_default<P: Pow>() -> bool {
    TypeId::of::<BlinnPhong<P>>() == TypeId::of::<BlinnPhong>()
}

/// A type name shown without its module paths (see [`label`]).
#[derive(Debug, Clone, Copy)]
pub struct Label(&'static str);

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut rest = self.0;
        while !rest.is_empty() {
            let end = rest.find(['<', '>', ',', ' ']).unwrap_or(rest.len());
            let (path, tail) = rest.split_at(end);
            f.write_str(path.rsplit("::").next().unwrap_or(path))?;
            let mut tail = tail.chars();
            if let Some(c) = tail.next() {
                fmt::Write::write_char(f, c)?;
            }
            rest = tail.as_str();
        }
        Ok(())
    }
}
