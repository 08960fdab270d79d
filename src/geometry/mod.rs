//! Geometry: the direction and colour triples ([`Vec3`](crate::Vec3), [`Rgb`](crate::Rgb), their
//! per-channel operations written once in `triple`), and the two direction functions of the
//! model, [`reflect`](crate::reflect) and [`halfway`](crate::halfway).

pub(crate) mod halfway;
pub(crate) mod into;
pub(crate) mod reflect;
pub(crate) mod rgb;
pub(crate) mod triple;
pub(crate) mod vec3;
