//! Clipping curves to a window: an axis-aligned rectangle and Liang–Barsky clipping of
//! segments and polylines.

use serde::{Deserialize, Serialize};

use crate::game::{Point, FIELD};

/// An axis-aligned rectangle, the clipping window of [`Boundary::clipped`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rect {
    pub min: Point,
    pub max: Point,
}

impl Rect {
    /// The playing field `[0, 50] x [0, 50]`.
    pub const FIELD: Rect = Rect {
        min: Point::new(0.0, 0.0),
        max: Point::new(FIELD, FIELD),
    };

    pub(super) fn is_valid(&self) -> bool {
        let ok = |v: f64| v.is_finite();
        ok(self.min.x)
            && ok(self.min.y)
            && ok(self.max.x)
            && ok(self.max.y)
            && self.min.x <= self.max.x
            && self.min.y <= self.max.y
    }

    pub(super) fn corners(&self) -> [Point; 4] {
        [
            self.min,
            Point::new(self.max.x, self.min.y),
            self.max,
            Point::new(self.min.x, self.max.y),
        ]
    }
}

/// Liang–Barsky: the part of segment `p`–`q` inside `r`, with whether each end was cut.
pub(super) fn clip_segment(p: &Point, q: &Point, r: &Rect) -> Option<(Point, Point, bool, bool)> {
    let dx = q - p;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (pk, qk) in [
        (-dx.x, p.x - r.min.x),
        (dx.x, r.max.x - p.x),
        (-dx.y, p.y - r.min.y),
        (dx.y, r.max.y - p.y),
    ] {
        if pk == 0.0 {
            if qk < 0.0 {
                return None;
            }
        } else {
            let t = qk / pk;
            if pk < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0.is_nan() || t1.is_nan() || t0 > t1 {
        return None;
    }
    let a = if t0 > 0.0 { p + dx * t0 } else { *p };
    let b = if t1 < 1.0 { p + dx * t1 } else { *q };
    Some((a, b, t0 > 0.0, t1 < 1.0))
}

/// Clip a polyline to `r`, splitting it where it leaves the window.
pub(super) fn clip_polyline(points: &[Point], r: &Rect) -> Vec<Vec<Point>> {
    let mut pieces = Vec::new();
    let mut cur: Vec<Point> = Vec::new();
    for w in points.windows(2) {
        match clip_segment(&w[0], &w[1], r) {
            Some((a, b, cut_start, cut_end)) => {
                if cur.is_empty() || cut_start {
                    if cur.len() >= 2 {
                        pieces.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(a);
                }
                cur.push(b);
                if cut_end {
                    if cur.len() >= 2 {
                        pieces.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                }
            }
            None => {
                if cur.len() >= 2 {
                    pieces.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() >= 2 {
        pieces.push(cur);
    }
    // A closed loop cut once by the window comes out as two pieces that meet at the loop's
    // start; join them.
    if pieces.len() >= 2 && points.first() == points.last() {
        let last_end = pieces.last().and_then(|p| p.last()).copied();
        let first_start = pieces.first().and_then(|p| p.first()).copied();
        if last_end.is_some() && last_end == first_start && points.first() == first_start.as_ref() {
            if let Some(mut tail) = pieces.pop() {
                tail.pop();
                tail.extend(pieces[0].iter().copied());
                pieces[0] = tail;
            }
        }
    }
    pieces
}
