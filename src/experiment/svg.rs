//! Minimal SVG figures for the report: panels with axes, polylines, markers and text.
//! Pure string building, no I/O.

use std::fmt::Write;

/// Okabe–Ito colours (colour-blind safe), the same palette as the page.
pub const INVADER: &str = "#D55E00";
pub const DEFENDER: &str = "#0072B2";
pub const GOAL: &str = "#009E73";
pub const OPTIMAL: &str = "#CC79A7";
pub const INPUT_COLOURS: [&str; 3] = ["#E69F00", "#56B4E9", "#000000"];

/// A figure made of panels.
pub struct Figure {
    width: f64,
    height: f64,
    body: String,
}

/// A rectangle of the figure with a data range mapped onto it.
#[derive(Clone, Copy)]
pub struct Panel {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
    pub xr: (f64, f64),
    pub yr: (f64, f64),
}

impl Panel {
    pub fn px(&self, x: f64) -> f64 {
        self.x + (x - self.xr.0) / (self.xr.1 - self.xr.0) * self.w
    }
    pub fn py(&self, y: f64) -> f64 {
        self.y + self.h - (y - self.yr.0) / (self.yr.1 - self.yr.0) * self.h
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Figure {
    pub fn new(width: f64, height: f64) -> Self {
        Figure {
            width,
            height,
            body: String::new(),
        }
    }

    /// A panel with a frame, ticks, labels and a title.
    pub fn panel(&mut self, p: Panel, title: &str, xlabel: &str, ylabel: &str) -> Panel {
        write!(
            self.body,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#fff" stroke="#333" stroke-width="1"/>"##,
            p.x, p.y, p.w, p.h
        ).ok();
        for k in 0..=4 {
            let fx = p.xr.0 + (p.xr.1 - p.xr.0) * k as f64 / 4.0;
            let fy = p.yr.0 + (p.yr.1 - p.yr.0) * k as f64 / 4.0;
            let (x, y) = (p.px(fx), p.py(fy));
            write!(
                self.body,
                r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="#333"/><text x="{x:.1}" y="{:.1}" font-size="10" text-anchor="middle">{}</text>"##,
                p.y + p.h,
                p.y + p.h + 4.0,
                p.y + p.h + 15.0,
                tick(fx)
            ).ok();
            write!(
                self.body,
                r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#333"/><text x="{:.1}" y="{:.1}" font-size="10" text-anchor="end">{}</text>"##,
                p.x - 4.0,
                p.x,
                p.x - 6.0,
                y + 3.5,
                tick(fy)
            ).ok();
        }
        self.text(p.x + p.w / 2.0, p.y - 6.0, title, 12.0, "middle");
        self.text(p.x + p.w / 2.0, p.y + p.h + 30.0, xlabel, 11.0, "middle");
        write!(
            self.body,
            r##"<text transform="translate({:.1},{:.1}) rotate(-90)" font-size="11" text-anchor="middle">{}</text>"##,
            p.x - 32.0,
            p.y + p.h / 2.0,
            esc(ylabel)
        ).ok();
        p
    }

    /// A panel whose x axis is categories, one unit wide each (`p.xr` is set to
    /// `(0, labels.len())`): the category labels under it instead of numeric ticks.
    pub fn category_panel(
        &mut self,
        p: Panel,
        title: &str,
        labels: &[String],
        xlabel: &str,
        ylabel: &str,
    ) -> Panel {
        let p = Panel {
            xr: (0.0, labels.len().max(1) as f64),
            ..p
        };
        write!(
            self.body,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#fff" stroke="#333" stroke-width="1"/>"##,
            p.x, p.y, p.w, p.h
        ).ok();
        for k in 0..=4 {
            let fy = p.yr.0 + (p.yr.1 - p.yr.0) * k as f64 / 4.0;
            let y = p.py(fy);
            write!(
                self.body,
                r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#333"/><text x="{:.1}" y="{:.1}" font-size="10" text-anchor="end">{}</text>"##,
                p.x - 4.0,
                p.x,
                p.x - 6.0,
                y + 3.5,
                tick(fy)
            ).ok();
        }
        for (k, l) in labels.iter().enumerate() {
            let x = p.px(k as f64 + 0.5);
            self.text(x, p.y + p.h + 14.0, l, 9.0, "middle");
        }
        self.text(p.x + p.w / 2.0, p.y - 6.0, title, 12.0, "middle");
        self.text(p.x + p.w / 2.0, p.y + p.h + 30.0, xlabel, 11.0, "middle");
        write!(
            self.body,
            r##"<text transform="translate({:.1},{:.1}) rotate(-90)" font-size="11" text-anchor="middle">{}</text>"##,
            p.x - 32.0,
            p.y + p.h / 2.0,
            esc(ylabel)
        ).ok();
        p
    }

    pub fn text(&mut self, x: f64, y: f64, s: &str, size: f64, anchor: &str) {
        write!(
            self.body,
            r##"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}">{}</text>"##,
            esc(s)
        )
        .ok();
    }

    /// A polyline in data coordinates.
    pub fn line(
        &mut self,
        p: &Panel,
        pts: &[(f64, f64)],
        colour: &str,
        width: f64,
        dash: Option<&str>,
    ) {
        if pts.len() < 2 {
            return;
        }
        let mut d = String::new();
        for (k, &(x, y)) in pts.iter().enumerate() {
            write!(
                d,
                "{}{:.2},{:.2}",
                if k == 0 { "M" } else { "L" },
                p.px(x),
                p.py(y)
            )
            .ok();
        }
        let dash = dash
            .map(|s| format!(r#" stroke-dasharray="{s}""#))
            .unwrap_or_default();
        write!(
            self.body,
            r#"<path d="{d}" fill="none" stroke="{colour}" stroke-width="{width}"{dash}/>"#
        )
        .ok();
    }

    /// A step plot (for goal indices over time).
    pub fn steps(
        &mut self,
        p: &Panel,
        pts: &[(f64, f64)],
        colour: &str,
        width: f64,
        dash: Option<&str>,
    ) {
        let mut s = Vec::with_capacity(pts.len() * 2);
        for (k, &(x, y)) in pts.iter().enumerate() {
            if k > 0 {
                s.push((x, pts[k - 1].1));
            }
            s.push((x, y));
        }
        self.line(p, &s, colour, width, dash);
    }

    /// A circle of data radius `r` (or pixel radius when `pixel`).
    pub fn circle(
        &mut self,
        p: &Panel,
        x: f64,
        y: f64,
        r: f64,
        pixel: bool,
        stroke: &str,
        fill: &str,
    ) {
        let rp = if pixel {
            r
        } else {
            r / (p.xr.1 - p.xr.0) * p.w
        };
        write!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{rp:.2}" fill="{fill}" stroke="{stroke}" stroke-width="1.2"/>"#,
            p.px(x),
            p.py(y)
        ).ok();
    }

    /// A cross marker.
    pub fn cross(&mut self, p: &Panel, x: f64, y: f64, colour: &str) {
        let (cx, cy) = (p.px(x), p.py(y));
        write!(
            self.body,
            r#"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" stroke="{colour}" stroke-width="2"/>"#,
            cx - 5.0,
            cy - 5.0,
            cx + 5.0,
            cy + 5.0,
            cx - 5.0,
            cy + 5.0,
            cx + 5.0,
            cy - 5.0
        ).ok();
    }

    /// A legend row: a colour swatch and a label.
    pub fn legend(&mut self, x: f64, y: f64, items: &[(&str, &str)]) {
        let mut cx = x;
        for (colour, label) in items {
            write!(
                self.body,
                r#"<rect x="{cx:.1}" y="{:.1}" width="14" height="4" fill="{colour}"/>"#,
                y - 4.0
            )
            .ok();
            self.text(cx + 18.0, y, label, 11.0, "start");
            cx += 26.0 + 6.5 * label.len() as f64;
        }
    }

    pub fn finish(self) -> String {
        format!(
            r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif"><rect width="{w}" height="{h}" fill="#fafafa"/>{}</svg>"##,
            self.body,
            w = self.width,
            h = self.height
        )
    }
}

fn tick(v: f64) -> String {
    if v.abs() >= 100.0 || (v - v.round()).abs() < 1e-9 {
        format!("{:.0}", v)
    } else {
        format!("{:.2}", v)
    }
}
