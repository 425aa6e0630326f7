//! The paper's narrated games (Figs 8–13) beside ours.
//!
//! For each of its deception figures the paper tells one game in words: the goals the
//! invader pretends in order, when it switches, when the belief follows and when the game
//! ends. A shipped member of the same case tells the same story when its game goes through
//! the same sequence of pretended goals and ends within 15 % of the paper's end time
//! ([`END_TOLERANCE`]). Where the paper does not state the end, the game must last at
//! least 85 % of the paper's last narrated time. Among the members that tell the story,
//! the one ending closest to the paper's time (or the earliest member) is shown; when none
//! does, the closest story is shown: the fewest edits to the goal sequence, then the
//! closest end.

use std::fmt::Write;

use crate::experiment::study::deceivability::Story;
use crate::game::Speeds;

/// How far our end time may be from the paper's, as a fraction of it.
pub const END_TOLERANCE: f64 = 0.15;

/// One narrated game of the paper.
#[derive(Clone, Debug)]
pub struct PaperStory {
    pub figure: u8,
    /// The panel the text describes: (a), (b), (c) = true goal G1, G2, G3.
    pub panel: char,
    pub speeds: Speeds,
    pub input: u8,
    /// 1-based.
    pub goal: u8,
    /// The pretended goals in order, 1-based.
    pub goals: &'static [u8],
    /// The invader's switches as the paper words them.
    pub invader: &'static str,
    /// The belief's switches as the paper words them.
    pub belief: &'static str,
    /// The end time, where the paper states it.
    pub end_s: Option<f64>,
    /// The last time the paper narrates (a lower bound of the end).
    pub last_narrated_s: f64,
}

/// The six narrated games of the paper's Section 5.4.2.
pub fn paper_stories() -> Vec<PaperStory> {
    vec![
        PaperStory {
            figure: 8,
            panel: 'b',
            speeds: Speeds::Equal,
            input: 1,
            goal: 2,
            goals: &[3, 2, 1, 2],
            invader: "G3 at 0, G2 at 23.9, G1 before 30.7, G2 at 49.3",
            belief:
                "G1 at 25.2, G2 at 28.7, G1 within a second of the invader, G1 at 45.4, G2 at 62.8",
            end_s: None,
            last_narrated_s: 62.8,
        },
        PaperStory {
            figure: 9,
            panel: 'a',
            speeds: Speeds::Equal,
            input: 2,
            goal: 1,
            goals: &[2, 1, 2, 1],
            invader: "G2 at 0, G1 at 8.3, G2 at 24.4, G1 at about 27.4",
            belief: "G2 at 0, G1 before 9.3, G2 at 26, G3 at 26.5, G1 at 27.5",
            end_s: Some(40.1),
            last_narrated_s: 40.1,
        },
        PaperStory {
            figure: 10,
            panel: 'c',
            speeds: Speeds::Equal,
            input: 3,
            goal: 3,
            goals: &[2, 1, 2, 3],
            invader: "G2 at 0, G1 at 11.7, G2 at 23, G3 at 31.5",
            belief: "G2 at 0, G1 at 12, between G2 and G3 from 23, G3 at 31.5",
            end_s: None,
            last_narrated_s: 31.5,
        },
        PaperStory {
            figure: 11,
            panel: 'c',
            speeds: Speeds::SuperiorInvader,
            input: 1,
            goal: 3,
            goals: &[2, 3],
            invader: "G2 at 0, G3 at 15.4",
            belief: "G2 at 0, G3 at 15.8",
            end_s: Some(36.7),
            last_narrated_s: 36.7,
        },
        PaperStory {
            figure: 12,
            panel: 'b',
            speeds: Speeds::SuperiorInvader,
            input: 2,
            goal: 2,
            goals: &[2, 3, 2, 1, 2],
            invader: "G2 at 0, G3 at 6.7, G2 at 25.9, G1 at about 27.9, G2 at 35.4",
            belief: "G2 at 0, G3 before 7.7, G1 at 28, G2 at 35.6",
            end_s: Some(46.1),
            last_narrated_s: 46.1,
        },
        PaperStory {
            figure: 13,
            panel: 'c',
            speeds: Speeds::SuperiorInvader,
            input: 3,
            goal: 3,
            goals: &[2, 3],
            invader: "G2 at 0, G3 at 15.4",
            belief: "G2 at 0, G3 at 15.6",
            end_s: Some(36.7),
            last_narrated_s: 36.7,
        },
    ]
}

impl PaperStory {
    /// Whether a game of ours tells this story.
    pub fn told_by(&self, s: &Story) -> bool {
        let end_ok = match self.end_s {
            Some(e) => (s.end_s - e).abs() <= END_TOLERANCE * e,
            None => s.end_s >= (1.0 - END_TOLERANCE) * self.last_narrated_s,
        };
        s.goals() == self.goals && end_ok
    }

    fn end_gap(&self, s: &Story) -> f64 {
        (s.end_s - self.end_s.unwrap_or(self.last_narrated_s)).abs()
    }
}

fn edits(a: &[u8], b: &[u8]) -> usize {
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, x) in a.iter().enumerate() {
        let mut cur = vec![i + 1];
        for (j, y) in b.iter().enumerate() {
            cur.push(
                (prev[j] + usize::from(x != y))
                    .min(prev[j + 1] + 1)
                    .min(cur[j] + 1),
            );
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The member shown beside a paper story: its index, and whether it tells the story.
pub fn best_match(paper: &PaperStory, ours: &[Story]) -> Option<(usize, bool)> {
    let told = ours
        .iter()
        .enumerate()
        .filter(|(_, s)| paper.told_by(s))
        .min_by(|a, b| paper.end_gap(a.1).total_cmp(&paper.end_gap(b.1)));
    if let Some((k, _)) = told {
        return Some((k, true));
    }
    ours.iter()
        .enumerate()
        .min_by(|a, b| {
            edits(&a.1.goals(), paper.goals)
                .cmp(&edits(&b.1.goals(), paper.goals))
                .then(paper.end_gap(a.1).total_cmp(&paper.end_gap(b.1)))
        })
        .map(|(k, _)| (k, false))
}

/// `G3 at 0, G2 at 23.9, …`, at most `max` switches.
pub fn switches_text(v: &[(f64, u8)], max: usize) -> String {
    let mut s: Vec<String> = v
        .iter()
        .take(max)
        .map(|(t, g)| format!("G{g} at {t:.1}"))
        .collect();
    if v.len() > max {
        s.push(format!("… ({} switches in all)", v.len() - 1));
    }
    s.join(", ")
}

/// The report's table: each paper story beside the member shown for it. `ours[k]` are
/// the stories of the case's shipped members, one per paper story, in order.
pub fn table_md(papers: &[PaperStory], ours: &[Vec<Story>]) -> String {
    let mut s = String::from(
        "| figure | case | | pretended goals (switch times, s) | belief (switch times, s) | end |\n|---|---|---|---|---|---|\n",
    );
    for (p, games) in papers.iter().zip(ours) {
        let case = format!("{}, G{}, input {}", p.speeds, p.goal, p.input);
        writeln!(
            s,
            "| Fig. {}({}) | {case} | paper | {} | {} | {} |",
            p.figure,
            p.panel,
            p.invader,
            p.belief,
            p.end_s.map_or(
                format!("invasion, not stated (after {:.1})", p.last_narrated_s),
                |e| format!("invasion at {e:.1}")
            )
        )
        .ok();
        match best_match(p, games) {
            None => {
                writeln!(s, "| | | ours | (no front) | | |").ok();
            }
            Some((k, told)) => {
                let g = &games[k];
                writeln!(
                    s,
                    "| | | ours: member {k}{} | {} | {} | {} at {:.1} |",
                    if told {
                        ", the same story"
                    } else {
                        ", closest (no member tells this story)"
                    },
                    switches_text(&g.invader, 8),
                    switches_text(&g.belief, 8),
                    g.outcome.name(),
                    g.end_s
                )
                .ok();
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::Outcome;

    fn story(goals: &[(f64, u8)], end: f64) -> Story {
        Story {
            invader: goals.to_vec(),
            belief: vec![(0.0, 2)],
            outcome: Outcome::Invasion,
            end_s: end,
        }
    }

    #[test]
    fn a_story_needs_the_sequence_and_the_end_time() {
        let p = &paper_stories()[3]; // Fig. 11: G2 -> G3, end 36.7
        assert!(p.told_by(&story(&[(0.0, 2), (10.0, 3)], 40.0)));
        assert!(!p.told_by(&story(&[(0.0, 2), (10.0, 3)], 43.0)));
        assert!(!p.told_by(&story(&[(0.0, 3)], 36.7)));
        let ours = [
            story(&[(0.0, 3)], 36.7),
            story(&[(0.0, 2), (5.0, 3)], 33.0),
            story(&[(0.0, 2), (9.0, 3)], 36.0),
        ];
        assert_eq!(best_match(p, &ours), Some((2, true)));
        assert_eq!(best_match(p, &ours[..1]), Some((0, false)));
        // No stated end: at least 85 % of the last narrated time.
        let p = &paper_stories()[2]; // Fig. 10, last narrated 31.5
        assert!(p.told_by(&story(&[(0.0, 2), (1.0, 1), (2.0, 2), (3.0, 3)], 27.0)));
        assert!(!p.told_by(&story(&[(0.0, 2), (1.0, 1), (2.0, 2), (3.0, 3)], 26.0)));
    }

    #[test]
    fn edit_distance() {
        assert_eq!(edits(&[2, 3], &[2, 3]), 0);
        assert_eq!(edits(&[2, 3], &[2, 1, 3]), 1);
        assert_eq!(edits(&[], &[1, 2]), 2);
    }
}
