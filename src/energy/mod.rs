//! Energy conservation: the normalised BRDF factors ([`normalized`](crate::normalized)), the
//! albedo quadrature ([`albedo`](crate::albedo)) and the exponent conversion between the lobes
//! ([`phong_to_blinn_phong`](crate::phong_to_blinn_phong)).

pub mod albedo;
pub(crate) mod conversion;
pub mod normalized;
