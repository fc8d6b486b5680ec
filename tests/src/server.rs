//! A static file server on loopback for the built app: Python's `http.server`, the server the
//! README gives clinics (`make serve`), one per test.

use std::net::TcpListener;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};

/// Python's threading server with the headers the app may be served with; the isolated variant
/// adds COOP and COEP.
const SERVER: &str = r#"
import functools, http.server, sys
isolated = sys.argv[3] == "1"
class Handler(http.server.SimpleHTTPRequestHandler):
    def end_headers(self):
        if isolated:
            self.send_header("Cross-Origin-Opener-Policy", "same-origin")
            self.send_header("Cross-Origin-Embedder-Policy", "require-corp")
        super().end_headers()
    def log_message(self, *args):
        pass
handler = functools.partial(Handler, directory=sys.argv[2])
http.server.ThreadingHTTPServer(("127.0.0.1", int(sys.argv[1])), handler).serve_forever()
"#;

/// A running server; it stops when dropped.
pub struct StaticServer {
    child: Child,
    /// The origin to open, such as `http://127.0.0.1:41234`.
    pub origin: String,
}

impl StaticServer {
    /// Serves `root` on a free loopback port.
    pub fn start(root: &Path) -> Result<StaticServer> {
        StaticServer::start_with(root, false)
    }

    /// Serves `root` cross-origin isolated (COOP and COEP headers), so the page's
    /// `performance.now()` has a 5 µs resolution instead of 100 µs (docs/design.md, Toolchain).
    pub fn start_isolated(root: &Path) -> Result<StaticServer> {
        StaticServer::start_with(root, true)
    }

    fn start_with(root: &Path, isolated: bool) -> Result<StaticServer> {
        let port = TcpListener::bind("127.0.0.1:0")?.local_addr()?.port();
        let child = Command::new("python3")
            .args(["-c", SERVER, &port.to_string()])
            .arg(root)
            .arg(if isolated { "1" } else { "0" })
            .stdout(Stdio::null())
            .spawn()
            .context("starting python3's http.server")?;
        let server = StaticServer {
            child,
            origin: format!("http://127.0.0.1:{port}"),
        };
        let deadline = Instant::now() + Duration::from_secs(10);
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            if Instant::now() > deadline {
                bail!("python3's http.server did not listen on port {port}");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(server)
    }
}

impl Drop for StaticServer {
    fn drop(&mut self) {
        self.child.kill().ok();
        self.child.wait().ok();
    }
}
