//! A reproduction's plan from the flags, and what the report states of it.

use feint::deception::settings::Preset;
use feint::experiment::report::plan::Plan;
use feint::experiment::report::Setup;
use feint::experiment::robustness::RobustBudget;

use super::Args;

/// The plan of `a`'s flags.
pub(super) fn of(a: &Args) -> Result<Plan, String> {
    let (pop, gens) = match (a.quick, a.pop, a.gens) {
        (_, Some(p), Some(g)) => (p, g),
        (true, p, g) => (p.unwrap_or(24), g.unwrap_or(6)),
        (false, p, g) => (
            p.unwrap_or(Preset::PAPER.pop),
            g.unwrap_or(Preset::PAPER.gens),
        ),
    };
    let robust = a.robust.then(|| {
        let b = if a.quick {
            RobustBudget::QUICK
        } else {
            RobustBudget::SHIPPED
        };
        RobustBudget {
            pop: a.robust_pop.unwrap_or(b.pop),
            gens: a.robust_gens.unwrap_or(b.gens),
            starts: a.robust_starts.unwrap_or(b.starts),
            ..b
        }
    });
    if robust.is_some() && !a.defender.is_distance_decrease() {
        return Err(format!(
            "--robust evolves against the paper's defender only, not {}",
            a.defender
        ));
    }
    let plan = Plan {
        pop,
        gens,
        seed: a.seed,
        defender: a.defender,
        paper_shipped: a.use_shipped_fronts,
        robust,
        held_out: a.held_out,
    };
    plan.validate()?;
    Ok(plan)
}

/// What the report states of `plan`, with the studies' files from `a`.
pub(super) fn setup(plan: &Plan, a: &Args) -> Setup {
    Setup {
        pop: plan.pop,
        gens: plan.gens,
        seed: plan.seed,
        defender: plan.defender,
        paper_shipped: plan.paper_shipped,
        held_out: plan.held_out,
        policies: a.policies.clone(),
        study: a.study.clone(),
        arms_race: a.arms_race.clone(),
        robust_limits: a.robust_limits.clone(),
    }
}
