//! The side-by-side ratios as an SVG bar chart (`ffvk-bench --svg FILE`), written by hand:
//! a few rectangles and labels do not need a plotting crate.
//!
//! The chart can also be drawn again from a saved run (`--chart-from RUN.txt`): the
//! table lines of the bench's output are parsed back with [`parse_table`].

use std::fmt::Write as _;

/// One scene's ratios: ffvk's time over each other backend's (below 1 = ffvk faster).
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Scene letter (`a`, `a-native`, ...).
    pub scene: String,
    /// ffvk/zink, ffvk/llvmpipe, ffvk/floor (NaN where there is none).
    pub ratios: [f64; 3],
}

/// The series, in [`Row::ratios`] order, with their colours.
pub const SERIES: [(&str, &str); 3] =
    [("ffvk / zink", "#4c78a8"), ("ffvk / llvmpipe", "#f58518"), ("ffvk / floor", "#54a24b")];

/// Parses the table lines of a bench run's stdout
/// (`scene | ffvk llvmpipe zink floor | r r r | first | what`).
pub fn parse_table(text: &str) -> Vec<Row> {
    let mut rows = Vec::new();
    for line in text.lines() {
        let cols: Vec<&str> = line.split('|').map(str::trim).collect();
        if cols.len() < 4 || cols[0] == "scene" {
            continue;
        }
        let ratios: Vec<f64> =
            cols[2].split_whitespace().map(|r| r.trim_end_matches(['x', '×']).parse().unwrap_or(f64::NAN)).collect();
        if ratios.len() != 3 || cols[0].is_empty() || cols[0].contains(' ') {
            continue;
        }
        rows.push(Row { scene: cols[0].to_string(), ratios: [ratios[0], ratios[1], ratios[2]] });
    }
    rows
}

/// The chart: one group of bars per scene, a dashed line at 1.0 (as fast as the other).
pub fn svg(rows: &[Row], title: &str) -> String {
    let (left, top, bar, gap, plot_h) = (48.0, 40.0, 16.0, 22.0, 220.0);
    let group = bar * 3.0 + gap;
    // Wide enough for the title (the run's header line).
    let width = (left + group * rows.len().max(1) as f64 + 16.0).max(660.0);
    let height = top + plot_h + 64.0;
    let finite = rows.iter().flat_map(|r| r.ratios).filter(|v| v.is_finite());
    let max = finite.fold(1.0f64, f64::max).max(1.2);
    let top_v = (max * 4.0).ceil() / 4.0;
    let y = |v: f64| top + plot_h * (1.0 - v / top_v);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
    let _ = writeln!(s, r#"<text x="{left}" y="16" font-size="13">{}</text>"#, escape(title));
    // Axis with ticks every 0.25.
    let mut v = 0.0;
    while v <= top_v + 1e-9 {
        let _ = writeln!(
            s,
            r##"<line x1="{left}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#dddddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">{v:.2}</text>"##,
            width - 16.0,
            y(v),
            y(v),
            left - 4.0,
            y(v) + 4.0
        );
        v += 0.25;
    }
    let _ = writeln!(
        s,
        r##"<line x1="{left}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#333333" stroke-dasharray="4 3"/>"##,
        width - 16.0,
        y(1.0),
        y(1.0)
    );
    for (i, r) in rows.iter().enumerate() {
        let x0 = left + gap / 2.0 + group * i as f64;
        for (k, &v) in r.ratios.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            let x = x0 + bar * k as f64;
            let _ = writeln!(
                s,
                r#"<rect x="{x:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{}: {} {v:.2}</title></rect>"#,
                y(v),
                bar - 2.0,
                (y(0.0) - y(v)).max(0.0),
                SERIES[k].1,
                escape(&r.scene),
                SERIES[k].0
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            x0 + bar * 1.5,
            top + plot_h + 14.0,
            escape(&r.scene)
        );
    }
    for (k, (name, color)) in SERIES.iter().enumerate() {
        let x = left + 130.0 * k as f64;
        let ly = top + plot_h + 36.0;
        let _ = writeln!(
            s,
            r#"<rect x="{x:.1}" y="{:.1}" width="10" height="10" fill="{color}"/><text x="{:.1}" y="{:.1}">{name}</text>"#,
            ly - 9.0,
            x + 14.0,
            ly
        );
    }
    let _ = writeln!(
        s,
        r##"<text x="{left}" y="{:.1}" fill="#555555">time ratio, median of per-repetition ratios; below the dashed line ffvk is faster</text>"##,
        top + plot_h + 56.0
    );
    s.push_str("</svg>\n");
    s
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    const RUN: &str = "\
scene    |     ffvk llvmpipe     zink    floor | ffvk/zink ffvk/llvmpipe ffvk/floor | ffvk first frame ms | what
a        |     8.35    14.40    15.10     7.43 |  0.55x         0.55x      1.18x |    120.0 | the slides
b        |    20.86    28.51    33.17        - |  0.55x         0.62x          - |     40.0 | quads
ffvk counters per frame, scene a: draws 3
";

    #[test]
    fn table_round_trips_into_a_chart() {
        let rows = parse_table(RUN);
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0], Row { scene: "a".into(), ratios: [0.55, 0.55, 1.18] });
        assert!(rows[1].ratios[2].is_nan());
        let s = svg(&rows, "test <run>");
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert_eq!(s.matches("<rect x=").count(), 5 + SERIES.len(), "five bars and the legend");
        assert!(s.contains("test &lt;run&gt;"));
    }
}
