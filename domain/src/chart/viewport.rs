//! The visible time window of a chart and the playhead: pan, zoom, playback and the clock shown,
//! as plain arithmetic so the app's mouse and keyboard handlers only call it.

use std::ops::Range;

use handscope_locale::Locale;

/// The shortest window a zoom reaches: a fifth of a second, ten frames at 50 Hz.
pub const MIN_WINDOW_SECS: f64 = 0.2;

/// A time window inside a recording's span.
#[derive(Clone, Debug, PartialEq)]
pub struct Viewport {
    /// The recording's span; the window never leaves it.
    pub span_secs: Range<f64>,
    /// The visible window.
    pub window_secs: Range<f64>,
}

impl Viewport {
    /// The whole of `span_secs` in view (a span shorter than [`MIN_WINDOW_SECS`] is widened).
    pub fn whole(span_secs: Range<f64>) -> Viewport {
        let end = span_secs.end.max(span_secs.start + MIN_WINDOW_SECS);
        let span_secs = span_secs.start..end;
        Viewport {
            window_secs: span_secs.clone(),
            span_secs,
        }
    }

    /// Width of the window in seconds.
    pub fn width_secs(&self) -> f64 {
        self.window_secs.end - self.window_secs.start
    }

    /// Scales the window by `factor` (below 1 zooms in) keeping the time `anchor` at the same
    /// place on screen; the window stays between [`MIN_WINDOW_SECS`] and the whole span.
    pub fn zoom(&mut self, factor: f64, anchor: f64) {
        let span_width = self.span_secs.end - self.span_secs.start;
        let width = (self.width_secs() * factor).clamp(MIN_WINDOW_SECS.min(span_width), span_width);
        let fraction = ((anchor - self.window_secs.start) / self.width_secs()).clamp(0.0, 1.0);
        let start = anchor - fraction * width;
        self.place(start, width);
    }

    /// Moves the window by `delta_secs` (positive moves later), stopping at the span's ends.
    pub fn pan(&mut self, delta_secs: f64) {
        self.place(self.window_secs.start + delta_secs, self.width_secs());
    }

    /// Moves the window, if needed, so that `time` is in view: a time past the right edge puts
    /// the window's left edge at `time` minus a tenth of its width, as a playhead scrolls.
    pub fn follow(&mut self, time: f64) {
        let width = self.width_secs();
        if time < self.window_secs.start || time > self.window_secs.end {
            self.place(time - 0.1 * width, width);
        }
    }

    /// The time in the middle of the window.
    pub fn centre(&self) -> f64 {
        0.5 * (self.window_secs.start + self.window_secs.end)
    }

    /// The whole span in view again.
    pub fn reset(&mut self) {
        self.window_secs = self.span_secs.clone();
    }

    fn place(&mut self, start: f64, width: f64) {
        let start = start
            .min(self.span_secs.end - width)
            .max(self.span_secs.start);
        self.window_secs = start..(start + width).min(self.span_secs.end);
    }
}

/// A drag that pans a chart: the pointer's pixel column and the window's start when it began.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    start_x_px: f64,
    start_window_secs: f64,
}

impl Drag {
    /// A drag starting at pixel column `x_px` over `viewport`.
    pub fn start(x_px: f64, viewport: &Viewport) -> Drag {
        Drag {
            start_x_px: x_px,
            start_window_secs: viewport.window_secs.start,
        }
    }

    /// Pans `viewport` for the pointer now at `x_px`, the window being `plot_width_px` pixels
    /// wide: the time under the pointer when the drag began stays under it (dragging right
    /// shows earlier times).
    pub fn pan_to(&self, x_px: f64, plot_width_px: f64, viewport: &mut Viewport) {
        let secs_per_px = viewport.width_secs() / plot_width_px.max(1.0);
        let start = self.start_window_secs - (x_px - self.start_x_px) * secs_per_px;
        viewport.pan(start - viewport.window_secs.start);
    }
}

/// Playback of a recording at its own clock: a playhead that moves at `speed` while playing.
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// The playhead, in seconds of the recording's clock.
    pub time_secs: f64,
    /// Recording seconds per wall-clock second.
    pub speed: f64,
    /// Whether the playhead moves.
    pub playing: bool,
}

impl Playback {
    /// Paused at `start`, at normal speed.
    pub fn at(start: f64) -> Playback {
        Playback {
            time_secs: start,
            speed: 1.0,
            playing: false,
        }
    }

    /// Moves the playhead by `wall_secs` of wall-clock time at the playback speed; playback
    /// pauses at the end of `span`.
    pub fn advance(&mut self, wall_secs: f64, span: &Range<f64>) {
        if !self.playing {
            return;
        }
        self.time_secs += wall_secs * self.speed;
        if self.time_secs >= span.end {
            self.time_secs = span.end;
            self.playing = false;
        }
    }

    /// Jumps by `delta_secs` (negative jumps back), staying inside `span`.
    pub fn jump(&mut self, delta_secs: f64, span: &Range<f64>) {
        self.time_secs = (self.time_secs + delta_secs).clamp(span.start, span.end);
    }
}

/// A time on the recording's clock as `h:mm:ss.s` (hours only when there are any), the way the
/// page shows the playhead and the cursor, the tenths after `locale`'s decimal mark (`00:09,9`
/// in Italian); negative times get a minus sign.
pub fn format_clock(locale: Locale, time_secs: f64) -> String {
    let mark = locale.decimal_mark();
    let sign = if time_secs < 0.0 { "-" } else { "" };
    let tenths = (time_secs.abs() * 10.0).round() as u64;
    let (hours, minutes) = (tenths / 36_000, tenths / 600 % 60);
    let seconds = tenths % 600;
    let (whole, tenth) = (seconds / 10, seconds % 10);
    if hours > 0 {
        format!("{sign}{hours}:{minutes:02}:{whole:02}{mark}{tenth}")
    } else {
        format!("{sign}{minutes:02}:{whole:02}{mark}{tenth}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drag_keeps_the_grabbed_time_under_the_pointer() {
        let mut view = Viewport::whole(0.0..100.0);
        view.zoom(0.1, 50.0);
        let start = view.window_secs.start;
        let drag = Drag::start(300.0, &view);
        // 10 s over 500 px: 100 px to the right shows 2 s earlier.
        drag.pan_to(400.0, 500.0, &mut view);
        assert!(
            (view.window_secs.start - (start - 2.0)).abs() < 1e-9,
            "{view:?}"
        );
        // Measured from the drag's start, not accumulated: back at 300 px is back at the start.
        drag.pan_to(300.0, 500.0, &mut view);
        assert!((view.window_secs.start - start).abs() < 1e-9);
        // Dragging far stops at the span's edge.
        drag.pan_to(1e6, 500.0, &mut view);
        assert_eq!(view.window_secs.start, 0.0);
    }

    #[test]
    fn reset_shows_the_whole_span_and_centre_is_the_middle() {
        let mut view = Viewport::whole(10.0..30.0);
        view.zoom(0.5, 12.0);
        assert!(view.centre() < 20.0);
        view.reset();
        assert_eq!(view.window_secs, 10.0..30.0);
        assert_eq!(view.centre(), 20.0);
    }

    #[test]
    fn zoom_keeps_the_anchor_in_place_and_stays_inside_the_span() {
        let mut view = Viewport::whole(0.0..100.0);
        view.zoom(0.5, 25.0);
        assert_eq!(view.window_secs, 12.5..62.5);
        view.zoom(1e-9, 30.0);
        assert!((view.width_secs() - MIN_WINDOW_SECS).abs() < 1e-12);
        view.zoom(1e9, 30.0);
        assert_eq!(view.window_secs, 0.0..100.0);
    }

    #[test]
    fn pan_and_follow_stop_at_the_ends() {
        let mut view = Viewport::whole(0.0..100.0);
        view.zoom(0.1, 0.0);
        assert_eq!(view.window_secs, 0.0..10.0);
        view.pan(-5.0);
        assert_eq!(view.window_secs, 0.0..10.0);
        view.pan(95.0);
        assert_eq!(view.window_secs, 90.0..100.0);
        view.follow(50.0);
        assert_eq!(view.window_secs, 49.0..59.0);
        view.follow(52.0);
        assert_eq!(view.window_secs, 49.0..59.0, "in view: no move");
    }

    #[test]
    fn playback_moves_at_its_speed_pauses_at_the_end_and_jumps_inside_the_span() {
        let span = 10.0..20.0;
        let mut playback = Playback::at(10.0);
        playback.advance(1.0, &span);
        assert_eq!(playback.time_secs, 10.0, "paused");
        playback.playing = true;
        playback.speed = 4.0;
        playback.advance(0.5, &span);
        assert_eq!(playback.time_secs, 12.0);
        playback.advance(10.0, &span);
        assert_eq!((playback.time_secs, playback.playing), (20.0, false));
        playback.jump(-5.0, &span);
        assert_eq!(playback.time_secs, 15.0);
        playback.jump(-50.0, &span);
        assert_eq!(playback.time_secs, 10.0);
    }

    #[test]
    fn clock_shows_minutes_seconds_and_tenths() {
        assert_eq!(format_clock(Locale::En, 0.0), "00:00.0");
        assert_eq!(format_clock(Locale::En, 83.44), "01:23.4");
        assert_eq!(format_clock(Locale::En, 3725.06), "1:02:05.1");
        assert_eq!(format_clock(Locale::En, -1.5), "-00:01.5");
        assert_eq!(format_clock(Locale::It, 9.94), "00:09,9");
        assert_eq!(format_clock(Locale::De, 3725.06), "1:02:05,1");
    }
}
