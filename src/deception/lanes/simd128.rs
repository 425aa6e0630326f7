//! The WebAssembly build of the lanes engine: the generic engine of `run` in a module
//! compiled with the `simd128` target feature (`cargo xtask` builds the workers' module
//! and the wasm tests so; a wasm module cannot test for instructions at run time the way
//! x86-64 does, so the feature is the whole module's). The compiler then holds two lanes' `f64`s in one `v128`
//! register; the arithmetic is the same IEEE operations in the same order, so the games
//! are the scalar game's bit for bit, as on x86-64.
//!
//! The page's pool workers evaluate with this build ([`crate::deception::problem`]'s
//! `evaluate_rows`); `cargo xtask bench-web` times it against one game at a time.

/// Whether this module was compiled with 128-bit SIMD: a wasm32 build with `simd128`.
pub const AVAILABLE: bool = cfg!(all(target_arch = "wasm32", target_feature = "simd128"));
