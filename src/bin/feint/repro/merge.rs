//! `feint repro --merge`: the report from the folders of all the shards of one run.

use std::path::PathBuf;
use std::time::Instant;

use feint::deception::front::FrontFile;
use feint::experiment::report::{build, ReportInputs};

use super::plan::{ShardFile, SHARD_FILE, SHARD_FORMAT};
use super::{print_times, write_report, Args};
use crate::io::write_atomic;
use crate::policies::Disk;

/// Assemble the report from the folders of all the shards of one run, after checking
/// that they are that: one budget, every shard once, every front there. Nothing is
/// written before all of it is checked.
pub(super) fn merge(a: &Args, t0: Instant, c0: crate::cpu::Reading) -> Result<(), String> {
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::new();
    for d in &a.merge {
        let p = d.join(SHARD_FILE);
        if !d.is_dir() {
            return Err(format!("shard folder {} does not exist", d.display()));
        }
        if !p.exists() {
            return Err(format!(
                "{} is not a finished shard of feint repro: it has no {SHARD_FILE}",
                d.display()
            ));
        }
        let f: ShardFile = serde_json::from_str(&crate::io::read_text(&p)?)
            .map_err(|e| format!("{}: not a shard file of feint repro ({e})", p.display()))?;
        if f.format != SHARD_FORMAT || f.version != 1 {
            return Err(format!(
                "{}: not a version 1 {SHARD_FORMAT} file",
                p.display()
            ));
        }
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
    let mut owner: Vec<Option<&PathBuf>> = vec![None; n as usize];
    for (d, f) in &shards {
        let slot = &mut owner[f.shard.k as usize - 1];
        if let Some(other) = slot {
            return Err(format!(
                "shard {}/{n} is given twice, {} and {}: give each shard once",
                f.shard.k,
                other.display(),
                d.display()
            ));
        }
        *slot = Some(d);
    }
    if let Some(k) = owner.iter().position(Option::is_none) {
        return Err(format!(
            "shard {}/{n} is missing: give the folders of all {n} shards",
            k + 1
        ));
    }
    let runs = plan.runs();
    for (d, f) in &shards {
        let want: Vec<String> = runs
            .iter()
            .enumerate()
            .filter(|(i, _)| f.shard.owns(*i))
            .map(|(_, r)| r.name())
            .collect();
        if f.runs != want {
            return Err(format!(
                "{}: its runs are not those of shard {}/{n} of this budget",
                d.display(),
                f.shard.k
            ));
        }
    }
    let mut evolved = Vec::new();
    let mut texts = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        let d = owner[i % n as usize].unwrap_or(d0);
        let p = r.path(d, plan.defender);
        let text = crate::io::read_text(&p).map_err(|e| {
            format!(
                "{e}; shard folder {} lacks the front of {}",
                d.display(),
                r.name()
            )
        })?;
        let f = FrontFile::parse(&text).map_err(|e| format!("{}: {e}", p.display()))?;
        evolved.push((*r, f));
        texts.push((r.path(&a.out, plan.defender), text));
    }
    let inputs = ReportInputs::load(plan.setup(a), plan.evolved(evolved), &Disk)?;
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
