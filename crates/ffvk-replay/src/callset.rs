//! glretrace's call sets (`-S 12,40-50,frame`): which calls get a snapshot.
//!
//! Grammar (apitrace's, minus `@file`): comma-separated items, each `*`,
//! `frame` (calls that end a frame: swaps), `draw` (draw calls), `fbo`
//! (framebuffer binds), `N`, `N-M`, `N-` or `-M`, optionally followed by
//! `/STEP` to keep every STEP-th call of a range.

/// What kind of call is being asked about.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CallKind {
    /// Ends a frame (eglSwapBuffers, glXSwapBuffers, ...).
    pub frame: bool,
    /// Draws (glDrawArrays, glDrawElements, glEnd, glCallList, ...).
    pub draw: bool,
    /// Changes the render target (glBindFramebuffer).
    pub fbo: bool,
}

#[derive(Clone, Debug, PartialEq, Eq)]
enum Item {
    Range { first: u32, last: u32, step: u32 },
    Frame,
    Draw,
    Fbo,
}

/// A parsed call set.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CallSet {
    items: Vec<Item>,
}

impl CallSet {
    /// Every frame-ending call (glretrace's default for `-s` without `-S`).
    pub fn frames() -> Self {
        CallSet { items: vec![Item::Frame] }
    }

    /// Parses the `-S` argument.
    pub fn parse(s: &str) -> Result<Self, String> {
        let mut items = Vec::new();
        for raw in s.split([',', ' ']).map(str::trim).filter(|t| !t.is_empty()) {
            let (body, step) = match raw.split_once('/') {
                Some((b, st)) => {
                    let step: u32 = st.parse().map_err(|_| format!("bad step `{st}` in call set `{s}`"))?;
                    (b, step.max(1))
                }
                None => (raw, 1),
            };
            let num = |t: &str| t.parse::<u32>().map_err(|_| format!("bad call number `{t}` in call set `{s}`"));
            let item = match body {
                "frame" => Item::Frame,
                "draw" => Item::Draw,
                "fbo" => Item::Fbo,
                "*" => Item::Range { first: 0, last: u32::MAX, step },
                _ => match body.split_once('-') {
                    Some((a, b)) => {
                        let first = if a.is_empty() { 0 } else { num(a)? };
                        let last = if b.is_empty() { u32::MAX } else { num(b)? };
                        if last < first {
                            return Err(format!("empty range `{body}` in call set `{s}`"));
                        }
                        Item::Range { first, last, step }
                    }
                    None => {
                        let n = num(body)?;
                        Item::Range { first: n, last: n, step: 1 }
                    }
                },
            };
            items.push(item);
        }
        if items.is_empty() {
            return Err(format!("empty call set `{s}`"));
        }
        Ok(CallSet { items })
    }

    /// Whether call `no` of the given kind is in the set.
    pub fn contains(&self, no: u32, kind: CallKind) -> bool {
        self.items.iter().any(|it| match *it {
            Item::Range { first, last, step } => no >= first && no <= last && (no - first).is_multiple_of(step),
            Item::Frame => kind.frame,
            Item::Draw => kind.draw,
            Item::Fbo => kind.fbo,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_steps_and_keywords() {
        let s = CallSet::parse("12,40-50/5,frame").unwrap();
        let plain = CallKind::default();
        assert!(s.contains(12, plain));
        assert!(!s.contains(13, plain));
        assert!(s.contains(45, plain) && !s.contains(46, plain) && s.contains(50, plain));
        assert!(s.contains(999, CallKind { frame: true, ..plain }));
        assert!(CallSet::parse("*").unwrap().contains(7, plain));
        assert!(CallSet::parse("100-").unwrap().contains(u32::MAX - 1, plain));
        assert!(CallSet::parse("5-2").is_err());
        assert!(CallSet::parse("x").is_err());
        assert!(CallSet::parse("").is_err());
    }
}
