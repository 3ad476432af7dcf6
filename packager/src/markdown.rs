//! A Markdown file of `docs/` as sections of the FMU documentation: one section per `##`
//! heading (the `#` title is dropped). Links to other pages of `docs/` become plain text,
//! since the FMU ships only its own page.

use pulldown_cmark::{html, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

use crate::section::Section;

/// The anchor of a heading: lower case, runs of other characters as one `-`.
fn slug(title: &str) -> String {
    let mut s = String::new();
    for c in title.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('-') && !s.is_empty() {
            s.push('-');
        }
    }
    s.trim_end_matches('-').to_string()
}

/// The `##` sections of `markdown`, rendered to HTML.
pub fn sections(markdown: &str) -> Vec<Section> {
    let mut out: Vec<(String, Vec<Event>)> = Vec::new();
    let mut title: Option<String> = None;
    let mut in_h1 = false;
    // Inside a link to another page, which is dropped (its text is kept).
    let mut dropped_link = false;
    for event in Parser::new_ext(markdown, Options::ENABLE_TABLES) {
        match &event {
            Event::Start(Tag::Heading { level: HeadingLevel::H1, .. }) => in_h1 = true,
            Event::End(TagEnd::Heading(HeadingLevel::H1)) => in_h1 = false,
            Event::Start(Tag::Heading { level: HeadingLevel::H2, .. }) => title = Some(String::new()),
            Event::End(TagEnd::Heading(HeadingLevel::H2)) => {
                out.push((title.take().unwrap_or_default(), Vec::new()));
            }
            Event::Text(t) | Event::Code(t) if title.is_some() => title.as_mut().unwrap().push_str(t),
            _ if in_h1 || title.is_some() => {}
            Event::Start(Tag::Link { dest_url, .. }) if !dest_url.contains("://") => dropped_link = true,
            Event::End(TagEnd::Link) if dropped_link => dropped_link = false,
            _ => {
                if let Some((_, events)) = out.last_mut() {
                    events.push(event);
                }
            }
        }
    }
    out.into_iter()
        .map(|(title, events)| {
            let mut body = String::new();
            html::push_html(&mut body, events.into_iter());
            Section { id: slug(&title), title, html: body }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_on_level_two_headings_and_unlinks_other_pages() {
        let md = "# Page\n\nintro\n\n## First part\n\nsee [robot.md](robot.md) and \
                  [FMI](https://fmi-standard.org)\n\n## `Second`, part\n\n| a | b |\n|---|---|\n| 1 | 2 |\n";
        let s = sections(md);
        assert_eq!(s.len(), 2);
        assert_eq!((s[0].id.as_str(), s[0].title.as_str()), ("first-part", "First part"));
        assert!(s[0].html.contains("see robot.md and <a href=\"https://fmi-standard.org\">FMI</a>"), "{}", s[0].html);
        assert!(!s[0].html.contains("intro"));
        assert_eq!(s[1].id, "second-part");
        assert!(s[1].html.contains("<table>"));
    }

    #[test]
    fn the_model_page_has_equations_and_limitations() {
        let s = sections(include_str!("../../docs/model.md"));
        let titles: Vec<&str> = s.iter().map(|x| x.title.as_str()).collect();
        assert_eq!(titles, ["Kinematics", "Dynamics", "Limitations and validity"]);
        assert!(s.iter().all(|x| !x.html.contains(".md\"")), "a link to another docs page survived");
    }
}
