//! The specular lobes: the [`Specular`](crate::Specular) trait and its per-light geometry
//! [`Incidence`](crate::Incidence), and one file per lobe ([`Phong`](crate::Phong),
//! [`BlinnPhong`](crate::BlinnPhong)), each generic over its precision tier and with its own
//! parameters ([`Specular::Params`](crate::Specular::Params), read through
//! [`LobeParams`](crate::LobeParams)).

pub(crate) mod blinn_phong;
pub(crate) mod near_mirror;
pub(crate) mod phong;
pub(crate) mod specular;
