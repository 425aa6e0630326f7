//! `feint repro --merge`: the report from the folders of all the shards of one run.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use feint::deception::front::FrontFile;
use feint::experiment::report::{build, ReportInputs};

use feint::experiment::report::plan::{ShardFile, SHARD_FILE};
use feint::game::Speeds;

use super::plan;
use super::{print_times, write_report, Args};
use crate::io::write_atomic;
use crate::policies::{load_llp, Disk};

/// Assemble the report from the folders of all the shards of one run, after checking
/// that they are that: one budget, every shard once, every front there. Nothing is
/// written before all of it is checked.
pub(super) fn merge(a: &Args, t0: Instant, c0: crate::cpu::Reading) -> Result<(), String> {
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::new();
    for d in &a.merge {
        let p = d.join(SHARD_FILE);
        if !d.exists() {
            return Err(format!("shard folder {} does not exist", d.display()));
        }
        if !d.is_dir() {
            return Err(format!(
                "shard folder {} is a file, not a folder",
                d.display()
            ));
        }
        if !p.exists() {
            return Err(format!(
                "{} is not a finished shard of feint repro: it has no {SHARD_FILE}",
                d.display()
            ));
        }
        let f = ShardFile::parse(&crate::io::read_text(&p)?)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        shards.push((d.clone(), f));
    }
    let (d0, first) = &shards[0];
    let (n, plan) = (first.shard.n, first.plan.clone());
    for (d, f) in &shards[1..] {
        if f.plan != plan {
            return Err(format!(
                "{} and {} are shards of runs of different budgets or sources; merge the shards of one run",
                d0.display(),
                d.display()
            ));
        }
        if f.shard.n != n {
            return Err(format!(
                "{} is shard {}/{} but {} is shard {}/{}: merge the shards of one split",
                d0.display(),
                first.shard.k,
                n,
                d.display(),
                f.shard.k,
                f.shard.n
            ));
        }
    }
    // Allocated by the folders given, never by the N a file states.
    let mut owner: BTreeMap<u32, &PathBuf> = BTreeMap::new();
    for (d, f) in &shards {
        if let Some(other) = owner.insert(f.shard.k, d) {
            return Err(format!(
                "shard {}/{n} is given twice, {} and {}: give each shard once",
                f.shard.k,
                other.display(),
                d.display()
            ));
        }
    }
    if let Some(k) = (1..=n).find(|k| !owner.contains_key(k)) {
        return Err(format!(
            "shard {k}/{n} is missing: give the folders of all {n} shards"
        ));
    }
    let runs = plan.runs();
    let llps = Speeds::ALL
        .iter()
        .map(|&s| load_llp(&a.policies, s))
        .collect::<Result<Vec<_>, _>>()?;
    let mut evolved = Vec::new();
    let mut texts = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        let d = owner.get(&(i as u32 % n + 1)).copied().unwrap_or(d0);
        let p = r.path(d, plan.defender);
        let text = crate::io::read_text(&p).map_err(|e| {
            format!(
                "{e}; shard folder {} lacks the front of {}",
                d.display(),
                r.name()
            )
        })?;
        let f = FrontFile::parse(&text).map_err(|e| format!("{}: {e}", p.display()))?;
        plan.check_front(*r, &f, &llps[r.si])
            .map_err(|e| format!("{}: {e}", p.display()))?;
        evolved.push((*r, f));
        texts.push((r.path(&a.out, plan.defender), text));
    }
    let inputs = ReportInputs::load(plan::setup(&plan, a), plan.evolved(evolved), &Disk)?;
    let report = build(&inputs)?;
    for (p, text) in &texts {
        write_atomic(p, text.as_bytes())?;
    }
    write_report(&a.out, &report)?;
    print_times(
        &format!(
            "merged {n} shards into {}",
            a.out.join("REPORT.md").display()
        ),
        t0,
        c0,
    );
    Ok(())
}
