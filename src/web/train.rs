//! Train in the browser: FACL of both LLPs in a worker
//! (`www/lab/train-worker.js`), one [`crate::learn::Trainer`] epoch at a time, with the
//! capture test of paper Fig. 4 and the actor surface for the heat map.
//!
//! The trainer is the one `feint train-llp` runs, so the same scenario, epochs, seed and
//! weights give the same `feint-llp` file natively and in the page.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{install_panic_hook, js_error, to_js};
use crate::experiment::capture::{capture_cases, worst_error};
use crate::game::{Outcome, RewardWeights, Speeds, MAX_DIST};
use crate::learn::{FaclConfig, Trainer};
use crate::policy::{FuzzyController, Steer};

/// Outcome codes [`WebTrainer::run`] returns, one byte per epoch; `www/lab/train-worker.js`
/// (`OUTCOMES`) reads them in this order.
fn outcome_code(o: Outcome) -> u8 {
    match o {
        Outcome::Capture => 0,
        Outcome::Invasion => 1,
        Outcome::Timeout => 2,
    }
}

/// The LLP inputs' ranges, in input order `[d_ID, d_G, alpha, beta]` (docs/MODEL.md, "Fuzzy inference").
const INPUT_RANGES: [(f64, f64); 4] = [
    (0.0, MAX_DIST),
    (0.0, MAX_DIST),
    (-std::f64::consts::PI, std::f64::consts::PI),
    (-std::f64::consts::PI, std::f64::consts::PI),
];

/// The largest heat map side, in cells.
const MAX_CELLS: u32 = 256;

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct CaptureCaseDto {
    goal: u8,
    outcome: &'static str,
    capture_point: Option<[f64; 2]>,
    optimal_capture_point: Option<[f64; 2]>,
    distance_to_optimal: Option<f64>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct CaptureTestDto {
    epoch: u32,
    /// The largest distance to the optimal capture point; `null` when a goal was not
    /// captured (the core's infinite error).
    worst: Option<f64>,
    cases: Vec<CaptureCaseDto>,
}

/// Both agents learning at once in one speed scenario.
#[wasm_bindgen]
pub struct WebTrainer {
    trainer: Trainer,
}

#[wasm_bindgen]
impl WebTrainer {
    /// As `feint train-llp --speeds S --epochs E --seed SEED --wi WI --wd WD` (the paper's
    /// rates otherwise); `seed` is a decimal string (a u64 does not fit a JS number).
    #[wasm_bindgen(constructor)]
    pub fn new(
        speeds: &str,
        epochs: u32,
        seed: &str,
        wi: f64,
        wd: f64,
    ) -> Result<WebTrainer, JsError> {
        install_panic_hook();
        let speeds = Speeds::parse(speeds).map_err(js_error)?;
        let seed = seed.trim().parse::<u64>().map_err(|_| {
            js_error(format!(
                "seed must be a whole number from 0 to {}, got {seed:?}",
                u64::MAX
            ))
        })?;
        let config = FaclConfig {
            epochs,
            weights: RewardWeights { wi, wd },
            ..FaclConfig::paper()
        };
        let trainer = Trainer::new(config, speeds, seed).map_err(js_error)?;
        Ok(WebTrainer { trainer })
    }

    /// Run up to `n` epochs (fewer at the end of training); one outcome code per epoch
    /// run: 0 capture, 1 invasion, 2 timeout.
    pub fn run(&mut self, n: u32) -> Vec<u8> {
        let mut out = Vec::with_capacity(n as usize);
        for _ in 0..n {
            if self.trainer.is_done() {
                break;
            }
            out.push(outcome_code(self.trainer.run_epoch().outcome));
        }
        out
    }

    /// Epochs run so far.
    #[wasm_bindgen(getter)]
    pub fn epoch(&self) -> u32 {
        self.trainer.epoch
    }

    /// The training budget in epochs.
    #[wasm_bindgen(getter)]
    pub fn epochs(&self) -> u32 {
        self.trainer.config.epochs
    }

    #[wasm_bindgen(getter, js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.trainer.is_done()
    }

    /// The capture test of the rule bases as they are now (paper Fig. 4): from the test
    /// start against each single goal, `{epoch, worst, cases: [{goal, outcome,
    /// capturePoint, optimalCapturePoint, distanceToOptimal}]}`.
    #[wasm_bindgen(js_name = captureTest)]
    pub fn capture_test(&self) -> Result<JsValue, JsError> {
        let cases = capture_cases(&self.trainer.to_file());
        let worst = worst_error(&cases);
        to_js(&CaptureTestDto {
            epoch: self.trainer.epoch,
            worst: worst.is_finite().then_some(worst),
            cases: cases
                .iter()
                .map(|c| CaptureCaseDto {
                    goal: c.goal,
                    outcome: c.outcome.name(),
                    capture_point: c.capture_point,
                    optimal_capture_point: c.optimal_capture_point,
                    distance_to_optimal: c.distance_to_optimal,
                })
                .collect(),
        })
    }

    /// The steering angle (the actor's output, clipped to the action range) of `agent`
    /// (`"invader"` or `"defender"`) over inputs `x` and `y` (0 `d_ID`, 1 `d_G`, 2 `alpha`,
    /// 3 `beta`), each across its range in `nx` and `ny` cells, the other inputs at
    /// `fixed[k]`: `ny` rows from the smallest `y` up, `nx` values each.
    pub fn surface(
        &self,
        agent: &str,
        x: u32,
        y: u32,
        fixed: &[f64],
        nx: u32,
        ny: u32,
    ) -> Result<Vec<f64>, JsError> {
        let ac = match agent {
            "invader" => &self.trainer.invader,
            "defender" => &self.trainer.defender,
            other => {
                return Err(js_error(format!(
                    "surface: agent must be \"invader\" or \"defender\", got {other:?}"
                )))
            }
        };
        surface(&ac.controller(), x, y, fixed, nx, ny).map_err(js_error)
    }

    /// The inputs' ranges, flat `[min0, max0, ..., min3, max3]`.
    #[wasm_bindgen(js_name = inputRanges)]
    pub fn input_ranges() -> Vec<f64> {
        INPUT_RANGES.iter().flat_map(|&(a, b)| [a, b]).collect()
    }

    /// Both rule bases as a `feint-llp` file (what `feint train-llp` writes).
    #[wasm_bindgen(js_name = toJson)]
    pub fn to_json(&self) -> String {
        self.trainer.to_file().to_json()
    }
}

fn surface(
    c: &FuzzyController,
    x: u32,
    y: u32,
    fixed: &[f64],
    nx: u32,
    ny: u32,
) -> Result<Vec<f64>, String> {
    if x > 3 || y > 3 || x == y {
        return Err(format!(
            "surface: x and y must be two different inputs 0 to 3, got {x} and {y}"
        ));
    }
    if fixed.len() != 4 || !fixed.iter().all(|v| v.is_finite()) {
        return Err(format!(
            "surface: fixed must hold 4 finite input values, got {fixed:?}"
        ));
    }
    if !(2..=MAX_CELLS).contains(&nx) || !(2..=MAX_CELLS).contains(&ny) {
        return Err(format!(
            "surface: nx and ny must be from 2 to {MAX_CELLS}, got {nx} and {ny}"
        ));
    }
    let at = |k: u32, i: u32, n: u32| {
        let (lo, hi) = INPUT_RANGES[k as usize];
        lo + (hi - lo) * f64::from(i) / f64::from(n - 1)
    };
    let mut f = [fixed[0], fixed[1], fixed[2], fixed[3]];
    let mut out = Vec::with_capacity((nx * ny) as usize);
    for j in 0..ny {
        f[y as usize] = at(y, j, ny);
        for i in 0..nx {
            f[x as usize] = at(x, i, nx);
            out.push(c.steer(&f));
        }
    }
    Ok(out)
}
