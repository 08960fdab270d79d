//! Support for testing shaders, the crate's own and its users': named physical
//! [`invariants`](crate::invariants), the float comparison ([`tolerance`](crate::tolerance)),
//! the edge-case inputs ([`edge`](crate::edge)), the registries of the crate's axes
//! ([`registry`](crate::registry)), and with the `proptest` feature the strategies and the kit.

pub mod edge;
pub mod invariants;
#[cfg(feature = "proptest")]
pub mod kit;
pub mod registry;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod tolerance;
