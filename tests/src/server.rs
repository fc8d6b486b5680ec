//! A static file server on loopback for the built app, one thread per test.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::thread::JoinHandle;

use anyhow::{Context as _, Result, anyhow};
use tiny_http::{Header, Response, Server};

/// A running server; it stops when dropped.
pub struct StaticServer {
    server: Arc<Server>,
    thread: Option<JoinHandle<()>>,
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
        let server = Arc::new(
            Server::http("127.0.0.1:0").map_err(|error| anyhow!("starting the server: {error}"))?,
        );
        let port = server
            .server_addr()
            .to_ip()
            .context("server has no IP address")?
            .port();
        let root = root.to_path_buf();
        let thread = {
            let server = Arc::clone(&server);
            std::thread::spawn(move || {
                for request in server.incoming_requests() {
                    let mut response = respond(&root, request.url());
                    if isolated {
                        for (name, value) in [
                            ("Cross-Origin-Opener-Policy", "same-origin"),
                            ("Cross-Origin-Embedder-Policy", "require-corp"),
                        ] {
                            response.add_header(
                                Header::from_bytes(name, value).expect("static header is valid"),
                            );
                        }
                    }
                    request.respond(response).ok();
                }
            })
        };
        Ok(StaticServer {
            server,
            thread: Some(thread),
            origin: format!("http://127.0.0.1:{port}"),
        })
    }
}

impl Drop for StaticServer {
    fn drop(&mut self) {
        self.server.unblock();
        if let Some(thread) = self.thread.take() {
            thread.join().ok();
        }
    }
}

fn respond(root: &Path, url: &str) -> Response<std::io::Cursor<Vec<u8>>> {
    let path = url.split(['?', '#']).next().unwrap_or("/");
    let relative = if path == "/" {
        "index.html"
    } else {
        path.trim_start_matches('/')
    };
    let Some(file) = resolve(root, relative) else {
        return Response::from_string("not found").with_status_code(404);
    };
    match std::fs::read(&file) {
        Ok(bytes) => Response::from_data(bytes).with_header(content_type(&file)),
        Err(_) => Response::from_string("not found").with_status_code(404),
    }
}

/// The file `relative` names inside `root`, refusing any path that climbs out of it.
fn resolve(root: &Path, relative: &str) -> Option<PathBuf> {
    if relative
        .split('/')
        .any(|part| part == ".." || part.contains('\\'))
    {
        return None;
    }
    Some(root.join(relative))
}

fn content_type(file: &Path) -> Header {
    let mime = match file.extension().and_then(|ext| ext.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript",
        Some("wasm") => "application/wasm",
        Some("css") => "text/css",
        Some("svg") => "image/svg+xml",
        Some("json" | "webmanifest") => "application/json",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    };
    Header::from_bytes("Content-Type", mime).expect("static header is valid")
}
