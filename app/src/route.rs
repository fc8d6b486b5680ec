//! Hash routing: `#/review` names the Review page.
//!
//! Hash routes work from any static file server, with no rewrite rules, which is how the app is
//! shipped; the mapping itself is a plain function so it needs no router crate.

use crate::adapters::window;

/// A page of the app, one per navigation entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Page {
    /// The session in progress: devices, live estimates (the landing page).
    Live,
    /// One recording against its ground truth.
    Review,
    /// Training a patient's model from calibration recordings.
    Calibrate,
    /// A patient's sessions over time.
    Progress,
}

impl Page {
    /// Every page, in navigation order.
    pub const ALL: [Page; 4] = [Page::Live, Page::Review, Page::Calibrate, Page::Progress];

    /// The page a location hash such as `#/review` names; unknown hashes land on Live.
    pub fn from_hash(hash: &str) -> Page {
        let slug = hash.trim_start_matches('#').trim_start_matches('/');
        Page::ALL
            .into_iter()
            .find(|page| page.slug() == slug)
            .unwrap_or(Page::Live)
    }

    /// The path segment of the page's hash.
    pub fn slug(self) -> &'static str {
        match self {
            Page::Live => "live",
            Page::Review => "review",
            Page::Calibrate => "calibrate",
            Page::Progress => "progress",
        }
    }

    /// The link target of the page's navigation entry.
    pub fn href(self) -> String {
        format!("#/{}", self.slug())
    }

    /// The message id of the navigation entry's text (`app-nav-live`, …).
    pub fn title_id(self) -> &'static str {
        match self {
            Page::Live => "app-nav-live",
            Page::Review => "app-nav-review",
            Page::Calibrate => "app-nav-calibrate",
            Page::Progress => "app-nav-progress",
        }
    }
}

/// The page the window's current location names.
pub fn current_page() -> Page {
    Page::from_hash(&window::location_hash())
}

/// Whether the window was opened at the app's bare address, with no page named: the landing.
pub fn is_bare_address() -> bool {
    window::location_hash()
        .trim_start_matches('#')
        .trim_start_matches('/')
        .is_empty()
}
