//! One section of the FMU's documentation page. A file of its own because the page
//! ([`crate::docs`]) lays the sections out and the Markdown of `docs/` ([`crate::markdown`])
//! is read into them.

/// One section of the page: its anchor, heading and HTML body (without the heading).
#[derive(Debug, Clone)]
pub struct Section {
    pub id: String,
    pub title: String,
    pub html: String,
}
