//! Load, derive and assemble a long chain (`seatdyn_suite::chain`), printing the time of
//! each phase: the large-model figures of docs/performance.md (issue 27 item 20).
//!
//! `cargo run --release --example large_model -- 667` (2001 DOFs); run it under
//! `/usr/bin/time -v` for the peak memory.

use std::time::Instant;

fn main() {
    let bodies: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("BODIES is a whole number"))
        .unwrap_or(200);
    let t = Instant::now();
    let model = seatdyn_suite::chain::load(bodies).expect("the chain loads");
    let load = t.elapsed();
    let t = Instant::now();
    let derived = seatdyn_derive::derive(&model).expect("the chain derives");
    let derive = t.elapsed();
    let d = &derived.description;
    let t = Instant::now();
    let m = d.matrices(&d.defaults());
    let assemble = t.elapsed();
    println!(
        "{} DOFs: load {:.1} ms, derive {:.1} ms, load + derive {:.1} ms, dense M C K f_c {:.1} ms (trace K {:.6e})",
        d.n_dof(),
        load.as_secs_f64() * 1e3,
        derive.as_secs_f64() * 1e3,
        (load + derive).as_secs_f64() * 1e3,
        assemble.as_secs_f64() * 1e3,
        m.k.trace()
    );
}
