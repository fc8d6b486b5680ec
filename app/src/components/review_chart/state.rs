//! The review chart's interaction state and what each input does to it, as plain Rust: the
//! component maps events to [`ChartAction`]s and redraws; the arithmetic is the domain's
//! (`Viewport`, `Drag`, `Playback`).

use std::rc::Rc;

use handscope_domain::chart::{Drag, EstimateSeries, Playback, ReviewLayout, ReviewView, Viewport};
use handscope_domain::recording::Recording;
use handscope_domain::units::AngleUnit;
use handscope_locale::Locale;

use crate::library::Estimated;

/// How far the jump buttons and keys move the playhead.
pub const JUMP_SECS: f64 = 5.0;

/// Something the user (or the animation loop) did to the chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChartAction {
    /// Pan by this fraction of the window's width (positive moves later).
    Pan(f64),
    /// Zoom by this factor (below 1 zooms in) about the window's centre.
    Zoom(f64),
    /// Zoom by this factor about the time under pixel column `x_px`.
    ZoomAt {
        /// The factor.
        factor: f64,
        /// The pointer's column, in canvas pixels.
        x_px: f64,
    },
    /// Show the whole recording.
    ShowWhole,
    /// Move the playhead by this many seconds, scrolling the window to it.
    Jump(f64),
    /// Start or pause playback.
    PlayPause,
    /// Set the playback speed, recording seconds per second.
    Speed(f64),
    /// The pointer went down at this column: a drag starts.
    PointerDown(f64),
    /// The pointer moved to this column: the drag pans, the cursor follows.
    PointerMove(f64),
    /// The pointer went up: the drag ends.
    PointerUp,
    /// The pointer left the chart: drag and cursor end.
    PointerLeave,
    /// An animation frame at this time (ms): playback advances.
    Frame(f64),
}

impl ChartAction {
    /// The action of a key press on the chart: arrows pan, + and − zoom, Home shows the whole
    /// recording, space plays or pauses, j and l jump 5 s.
    pub fn of_key(key: &str) -> Option<ChartAction> {
        Some(match key {
            "ArrowLeft" => ChartAction::Pan(-0.1),
            "ArrowRight" => ChartAction::Pan(0.1),
            "+" | "=" => ChartAction::Zoom(0.8),
            "-" => ChartAction::Zoom(1.25),
            "Home" => ChartAction::ShowWhole,
            " " => ChartAction::PlayPause,
            "j" => ChartAction::Jump(-JUMP_SECS),
            "l" => ChartAction::Jump(JUMP_SECS),
            _ => return None,
        })
    }
}

/// A recording on screen: what is shown, the playhead and the pointer.
pub struct ChartState {
    recording: Rc<Recording>,
    estimated: Option<Rc<Estimated>>,
    viewport: Viewport,
    playback: Playback,
    /// Where the last draw put the plot, to turn pixels into times.
    pub layout: Option<ReviewLayout>,
    hover_secs: Option<f64>,
    drag: Option<Drag>,
    last_frame_ms: Option<f64>,
    /// Whether the estimates have been drawn once (for the first-draw mark).
    pub drawn: bool,
    /// The unit of the angles drawn and read out.
    pub angles: AngleUnit,
    /// The language of the chart's texts and numbers.
    pub locale: Locale,
}

impl ChartState {
    /// The whole of `recording` in view, paused at its start.
    pub fn new(recording: Rc<Recording>, estimated: Option<Rc<Estimated>>) -> ChartState {
        let span = recording.time_span().unwrap_or((0.0, 1.0));
        ChartState {
            recording,
            estimated,
            viewport: Viewport::whole(span.0..span.1),
            playback: Playback::at(span.0),
            layout: None,
            hover_secs: None,
            drag: None,
            last_frame_ms: None,
            drawn: false,
            angles: AngleUnit::default(),
            locale: Locale::default(),
        }
    }

    /// Applies `action`. Returns whether playback has just started, so the caller starts the
    /// animation loop.
    pub fn apply(&mut self, action: ChartAction) -> bool {
        let span = self.viewport.span_secs.clone();
        match action {
            ChartAction::Pan(fraction) => self.viewport.pan(fraction * self.viewport.width_secs()),
            ChartAction::Zoom(factor) => self.viewport.zoom(factor, self.viewport.centre()),
            ChartAction::ZoomAt { factor, x_px } => {
                if let Some(anchor) = self.layout.as_ref().map(|l| l.time_at(x_px)) {
                    self.viewport.zoom(factor, anchor);
                }
            }
            ChartAction::ShowWhole => self.viewport.reset(),
            ChartAction::Jump(secs) => {
                self.playback.jump(secs, &span);
                self.viewport.follow(self.playback.time_secs);
            }
            ChartAction::PlayPause => {
                self.playback.playing = !self.playback.playing;
                self.last_frame_ms = None;
                return self.playback.playing;
            }
            ChartAction::Speed(speed) => self.playback.speed = speed,
            ChartAction::PointerDown(x_px) => self.drag = Some(Drag::start(x_px, &self.viewport)),
            ChartAction::PointerMove(x_px) => {
                let Some(layout) = self.layout.clone() else {
                    return false;
                };
                if let Some(drag) = self.drag {
                    let width = f64::from(layout.plot_x_px.end - layout.plot_x_px.start);
                    drag.pan_to(x_px, width, &mut self.viewport);
                }
                self.hover_secs = Some(layout.time_at(x_px));
            }
            ChartAction::PointerUp => self.drag = None,
            ChartAction::PointerLeave => {
                self.drag = None;
                self.hover_secs = None;
            }
            ChartAction::Frame(now_ms) => {
                let wall_secs = self
                    .last_frame_ms
                    .map_or(0.0, |last| (now_ms - last) / 1000.0);
                self.last_frame_ms = Some(now_ms);
                self.playback.advance(wall_secs, &span);
                self.viewport.follow(self.playback.time_secs);
            }
        }
        false
    }

    /// Whether the playhead moves.
    pub fn playing(&self) -> bool {
        self.playback.playing
    }

    /// The playhead's time.
    pub fn playhead_secs(&self) -> f64 {
        self.playback.time_secs
    }

    /// The time the read-out shows: under the pointer, else the playhead.
    pub fn cursor_secs(&self) -> f64 {
        self.hover_secs.unwrap_or(self.playback.time_secs)
    }

    /// Whether the chart has estimates to draw.
    pub fn has_estimates(&self) -> bool {
        self.estimated.is_some()
    }

    /// What to draw.
    pub fn view(&self) -> ReviewView<'_> {
        ReviewView {
            recording: &self.recording,
            estimates: self.estimated.as_deref().map(|e| EstimateSeries {
                times: &e.times,
                values: &e.values,
            }),
            window_secs: self.viewport.window_secs.clone(),
            cursor_secs: self.hover_secs.or(Some(self.playback.time_secs)),
            angles: self.angles,
            locale: self.locale,
        }
    }
}
