//! axe-core, Deque's accessibility checker, run inside the page: what it finds against WCAG 2.2
//! A and AA (contrast, names of controls, landmarks, headings…) in the state a test has brought
//! the page to.
//!
//! `make test` installs the pinned version from npm (`scripts/versions.sh`) and passes its
//! `axe.min.js` in `HANDSCOPE_AXE`; the harness injects it into the page over BiDi, which the
//! page's Content-Security-Policy does not apply to (the app itself never loads it).

use anyhow::{Context as _, Result, bail};

use crate::browser::Browser;

/// The rule sets checked: WCAG 2.0, 2.1 and 2.2 at levels A and AA, and axe's best practices
/// (landmarks, one main, headings in order).
const TAGS: &str = "['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice']";

/// axe-core's source, from the file `HANDSCOPE_AXE` names.
fn source() -> Result<String> {
    let Some(path) = std::env::var_os("HANDSCOPE_AXE") else {
        bail!(
            "HANDSCOPE_AXE is not set: it names axe-core's axe.min.js, which `scripts/setup.sh \
             test` installs (make test does both)"
        );
    };
    std::fs::read_to_string(&path).with_context(|| format!("reading axe-core from {path:?}"))
}

/// Every violation axe-core finds on the page as it is now, one line each: the rule, its
/// impact, what it asks and the first elements that break it.
pub fn violations(browser: &mut Browser) -> Result<Vec<String>> {
    if browser.eval("typeof axe === 'undefined'")? == true {
        browser.run_script(&source()?)?;
    }
    let found = browser.eval(&format!(
        "axe.run(document, {{ runOnly: {{ type: 'tag', values: {TAGS} }}, resultTypes: ['violations'] }}) \
           .then((results) => results.violations.map((v) => \
             `${{v.id}} (${{v.impact}}): ${{v.help}}: ` + \
             v.nodes.slice(0, 4).map((n) => n.target.join(' ') + (n.failureSummary ? ` [${{n.failureSummary.replace(/\\s+/g, ' ')}}]` : '')).join('; ')))"
    ))?;
    Ok(found
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|line| line.as_str().map(str::to_owned))
        .collect())
}
