//! Every page of the book is one of the doc-test pages of `chapters::book`, so a new page's Rust
//! examples cannot escape the tests.

#[test]
fn every_page_in_the_summary_is_doc_tested() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let summary = std::fs::read_to_string(format!("{root}/book/src/SUMMARY.md")).unwrap();
    let lib = std::fs::read_to_string(format!("{root}/chapters/src/lib.rs")).unwrap();
    let mut pages: Vec<&str> = summary
        .split("](")
        .skip(1)
        .map(|s| s.split(')').next().unwrap())
        .collect();
    // pages pulled into others with {{#include}}
    for dir in std::fs::read_dir(format!("{root}/book/src")).unwrap() {
        let text = std::fs::read_to_string(dir.unwrap().path()).unwrap_or_default();
        for part in text.split("{{#include ").skip(1) {
            let file = part.split("}}").next().unwrap();
            if file.ends_with(".md") {
                pages.push(Box::leak(file.to_string().into_boxed_str()));
            }
        }
    }
    assert!(pages.len() > 10);
    for page in pages {
        assert!(
            lib.contains(&format!("\"{page}\"")),
            "{page} is not doc-tested"
        );
    }
}
