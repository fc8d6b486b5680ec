//! `requestAnimationFrame` as a loop that belongs to a component: it stops, and frees its
//! callback, when the component goes away.

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};

use leptos::prelude::*;
use send_wrapper::SendWrapper;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// A per-frame loop made by [`use_animation_frame`].
#[derive(Clone)]
pub struct AnimationLoop {
    inner: Rc<Inner>,
}

/// The frame callback, dropped when the component goes away.
type FrameCallback = Closure<dyn FnMut(f64)>;

struct Inner {
    callback: RefCell<Option<FrameCallback>>,
    /// The pending request, to cancel it.
    pending: Cell<Option<i32>>,
}

/// Makes a loop that calls `on_frame(now_ms)` on each animation frame while it returns `true`.
/// [`AnimationLoop::start`] starts it (again). When the calling component is disposed, the pending
/// frame is cancelled and the callback dropped, so `on_frame` never runs on a disposed
/// component and nothing is kept alive by a cycle.
pub fn use_animation_frame(mut on_frame: impl FnMut(f64) -> bool + 'static) -> AnimationLoop {
    let inner = Rc::new(Inner {
        callback: RefCell::default(),
        pending: Cell::new(None),
    });
    let weak: Weak<Inner> = Rc::downgrade(&inner);
    *inner.callback.borrow_mut() = Some(Closure::new(move |now_ms: f64| {
        let Some(inner) = weak.upgrade() else {
            return;
        };
        inner.pending.set(None);
        if on_frame(now_ms) {
            inner.request();
        }
    }));
    // Cleanups run on the page's one thread; the wrapper only satisfies `on_cleanup`'s bound.
    let kept = SendWrapper::new(Rc::clone(&inner));
    on_cleanup(move || {
        if let (Some(handle), Some(window)) = (kept.pending.take(), web_sys::window()) {
            window.cancel_animation_frame(handle).ok();
        }
        kept.callback.borrow_mut().take();
    });
    AnimationLoop { inner }
}

impl AnimationLoop {
    /// Runs the loop from the next frame on, unless a frame is already requested.
    pub fn start(&self) {
        if self.inner.pending.get().is_none() {
            self.inner.request();
        }
    }
}

impl Inner {
    fn request(&self) {
        let callback = self.callback.borrow();
        let (Some(window), Some(callback)) = (web_sys::window(), callback.as_ref()) else {
            return;
        };
        let handle = window
            .request_animation_frame(callback.as_ref().unchecked_ref())
            .ok();
        self.pending.set(handle);
    }
}
