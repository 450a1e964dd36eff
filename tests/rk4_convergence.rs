//! RK4 convergence order of the closed loop: halving h divides the error by ~16.

use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};

fn state_at(t: f64, h: f64) -> nalgebra::SVector<f64, 19> {
    // Controller sampled every 1 ms in every run; only the RK4 step changes.
    let config = ClosedLoopConfig {
        integration_step_s: h,
        ..ClosedLoopConfig::default()
    };
    let mut cl = ClosedLoop::new(&config, Ambient::NOMINAL).unwrap();
    cl.advance_to(t).unwrap();
    cl.state().vector
}

#[test]
fn halving_the_step_reduces_the_error_sixteen_fold() {
    // t = 35 s: mid-way along the first horizontal ramp, every state moving.
    let t = 35.0;
    let reference = state_at(t, 1e-3 / 8.0);
    let e1 = (state_at(t, 1e-3) - reference).norm();
    let e2 = (state_at(t, 0.5e-3) - reference).norm();
    let e3 = (state_at(t, 0.25e-3) - reference).norm();
    println!(
        "errors: h = 1 ms {e1:e}, 0.5 ms {e2:e}, 0.25 ms {e3:e}; ratios {} {}",
        e1 / e2,
        e2 / e3
    );
    // Richardson: the reference itself carries ~e/4096 of the 1 ms error.
    assert!((12.0..20.0).contains(&(e1 / e2)), "ratio {}", e1 / e2);
    assert!((12.0..20.0).contains(&(e2 / e3)), "ratio {}", e2 / e3);
}
