//! The book is a course and the README a front door: the start page first and the physics before
//! the engine and the speed part; no development history (machines, dates of runs, numbered steps)
//! in the book, the README, the notebooks or the code's comments; a README short enough to read,
//! with its chapter table; displayed equations in KaTeX; and every chapter joined up with the notes'
//! section, its notebook, its exercises, its instructor's answers and captions for its figures.
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn page(name: &str) -> String {
    read(&root().join("book/src").join(name))
}

/// The chapter pages of Part I, in the notes' order, with their notebooks.
const CHAPTERS: &[(&str, &str)] = &[
    ("two-balls.md", "two-balls"),
    ("hard-rods.md", "hard-rods"),
    ("bouncer.md", "bouncer-bifurcation"),
    ("hard-disks.md", "equation-of-state"),
    ("maxwellization.md", "maxwellization"),
    ("kinetic-problems.md", "grad-distribution"),
    ("ion-electron.md", "ion-electron"),
    ("thermal-slip.md", "thermal-slip"),
    ("conduction.md", "conduction-profile"),
    ("convection.md", "convection"),
    ("couette.md", "couette"),
];

#[test]
fn the_summary_opens_with_the_start_page_and_puts_the_physics_first() {
    let summary = page("SUMMARY.md");
    let links: Vec<&str> = summary
        .lines()
        .filter_map(|l| Some(l.split_once("](")?.1.split_once(')')?.0))
        .collect();
    assert_eq!(links[0], "introduction.md", "the start page comes first");
    let at = |file: &str| {
        links
            .iter()
            .position(|l| *l == file)
            .unwrap_or_else(|| panic!("{file} is not in SUMMARY.md"))
    };
    let last_chapter = CHAPTERS.iter().map(|(f, _)| at(f)).max().unwrap();
    for (k, (file, _)) in CHAPTERS.iter().enumerate().skip(1) {
        assert!(
            at(file) > at(CHAPTERS[k - 1].0),
            "{file} is out of the notes' order"
        );
    }
    for later in [
        "engine.md",
        "measurements.md",
        "speed.md",
        "errata.md",
        "instructor.md",
    ] {
        assert!(
            at(later) > last_chapter,
            "{later} comes before a physics chapter"
        );
    }
    assert!(!root().join("book/src/speed-diary.md").exists());
}

/// Every text file of the product that a reader meets: the book, the READMEs, the notebooks, the
/// scripts and the workspace's sources (their doc comments).
fn product_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap().flatten() {
            let path = entry.path();
            let name = entry.file_name().to_string_lossy().into_owned();
            if path.is_dir() {
                if !matches!(name.as_str(), "target" | "figures" | "katex" | ".git") {
                    walk(&path, out);
                }
            } else if [".md", ".rs", ".py", ".sh", ".ipynb", ".toml", "Snakefile"]
                .iter()
                .any(|e| name.ends_with(e))
            {
                out.push(path);
            }
        }
    }
    let root = root();
    let mut files = Vec::new();
    for dir in [
        "engine",
        "chapters",
        "solutions",
        "exercises",
        "tests",
        "notebooks",
        "workflows",
    ] {
        walk(&root.join(dir), &mut files);
    }
    walk(&root.join("book/src"), &mut files);
    for f in [
        "README.md",
        "run-tests",
        "book/speed-tables.py",
        "book/speed-pairs.sh",
    ] {
        files.push(root.join(f));
    }
    files.retain(|f| !f.ends_with("tests/tests/book_course.rs"));
    files
}

/// The first piece of development history in `text`, if any: a processor's name, the date of a
/// run (four digits, two, two, joined by hyphens) or the word "step" followed by a number.
fn history(text: &str) -> Option<String> {
    // lines joined, without the comment markers, so that "step" at a line's end and its number at
    // the next one's start are read together
    let lower = text
        .lines()
        .map(|l| {
            l.trim_start()
                .trim_start_matches(['/', '!', '#', '*'])
                .trim()
        })
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase();
    for name in [
        "xeon", "epyc", "intel ", "amd ", "zen 1", "zen 3", "zen 4", "zen1", "zen4",
    ] {
        if let Some(k) = lower.find(name) {
            return Some(lower[k..].chars().take(40).collect());
        }
    }
    let b = lower.as_bytes();
    for k in (0..b.len()).filter(|&k| lower.is_char_boundary(k)) {
        let digits = |from: usize, n: usize| {
            b.get(from..from + n)
                .is_some_and(|s| s.iter().all(u8::is_ascii_digit))
        };
        let date = digits(k, 4)
            && b.get(k + 4) == Some(&b'-')
            && digits(k + 5, 2)
            && b.get(k + 7) == Some(&b'-')
            && digits(k + 8, 2)
            && (k == 0 || !b[k - 1].is_ascii_alphanumeric());
        let step = lower[k..].starts_with("step ")
            && digits(k + 5, 1)
            && (k == 0 || !b[k - 1].is_ascii_alphanumeric());
        if date || step {
            return Some(lower[k..].chars().take(40).collect());
        }
    }
    None
}

#[test]
fn the_history_detector_sees_machines_dates_and_steps() {
    // the examples are assembled here, so that this file does not hold what it looks for
    let step = |n: u32| format!("st{}p {n}", 'e');
    assert!(history(&format!("measured on the {}on", "Xe")).is_some());
    assert!(
        history(&format!(
            "a run of {}-{:02}-{:02}, at noon",
            2000 + 26,
            12,
            18
        ))
        .is_some()
    );
    assert!(history(&format!("since {} of the diary", step(13))).is_some());
    assert!(history("the second box of Fig. 2, in steps of 10⁻³").is_none());
    assert!(history("Fig. 2, steps 1–5").is_none());
    assert!(history(&format!("the sweep of st{}p\n/// 11 in the diary", 'e')).is_some());
}

#[test]
fn no_page_or_comment_carries_development_history() {
    let files = product_files();
    assert!(files.len() > 100, "only {} files found", files.len());
    let found: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let h = history(&read(f))?;
            Some(format!("{}: \"{h}\"", f.display()))
        })
        .collect();
    assert!(
        found.is_empty(),
        "history in the product:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_readme_is_a_front_door_with_the_chapter_table() {
    let readme = read(&root().join("README.md"));
    let lines = readme.lines().count();
    assert!(lines <= 90, "README.md has {lines} lines");
    let bins = std::fs::read_dir(root().join("chapters/src/bin")).unwrap();
    for entry in bins.flatten() {
        let name = entry
            .file_name()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        assert!(
            readme.contains(&format!("| `{name}` |")),
            "the README's table has no row for {name}"
        );
    }
    assert!(readme.contains("./run-tests"));
}

/// Displayed equations of a page: `$$` blocks (KaTeX) and the other kind, a line of its own that
/// is indented and stands between blank lines outside code blocks (Unicode text).
fn displayed_equations(text: &str) -> (usize, usize) {
    let (mut katex, mut plain, mut code) = (0, 0, false);
    let lines: Vec<&str> = text.lines().collect();
    for (k, l) in lines.iter().enumerate() {
        if l.trim_start().starts_with("```") {
            code = !code;
            continue;
        }
        if code {
            continue;
        }
        if l.trim_start().starts_with("$$") {
            katex += 1;
        } else if l.starts_with("  ")
            && !l.trim_start().starts_with(['-', '*', '|', '<', '!'])
            && !l.trim().is_empty()
            && lines
                .get(k.wrapping_sub(1))
                .is_some_and(|p| p.trim().is_empty())
            && lines.get(k + 1).is_none_or(|n| n.trim().is_empty())
        {
            plain += 1;
        }
    }
    (katex, plain)
}

#[test]
fn nine_in_ten_displayed_equations_are_katex() {
    assert_eq!(
        displayed_equations("a\n\n  x = 1\n\nb\n\n$$ y $$\n"),
        (1, 1)
    );
    let (mut katex, mut plain) = (0, 0);
    for entry in std::fs::read_dir(root().join("book/src"))
        .unwrap()
        .flatten()
    {
        if entry.path().extension().is_some_and(|e| e == "md") {
            let (k, p) = displayed_equations(&read(&entry.path()));
            katex += k;
            plain += p;
        }
    }
    assert!(katex >= 30, "only {katex} KaTeX equations");
    assert!(
        katex * 10 >= (katex + plain) * 9,
        "{katex} KaTeX against {plain} plain displayed equations"
    );
}

#[test]
fn every_chapter_links_the_notes_its_notebook_exercises_and_answers() {
    for &(file, notebook) in CHAPTERS {
        let text = page(file);
        let head: String = text.split("\n## ").next().unwrap().into();
        assert!(
            head.contains("*In the notes:*"),
            "{file} names no section of the notes"
        );
        assert!(
            head.contains('§') || head.contains("Problem"),
            "{file}: which section of the notes?"
        );
        let nb = format!("notebooks/{notebook}.ipynb");
        assert!(head.contains(&nb), "{file} does not link {nb}");
        assert!(root().join(&nb).exists(), "{nb} does not exist");
        assert!(
            head.contains("*Exercises:*"),
            "{file} does not point to its exercises"
        );
        assert!(
            head.contains("](instructor-answers.md#"),
            "{file} does not link its instructor's answers"
        );
    }
}

#[test]
fn every_figure_of_a_chapter_says_what_to_see() {
    for &(file, _) in CHAPTERS {
        let text = page(file);
        let lines: Vec<&str> = text.lines().collect();
        for (k, l) in lines.iter().enumerate() {
            if !l.starts_with("![") {
                continue;
            }
            let caption = lines[k + 1..]
                .iter()
                .find(|c| !c.trim().is_empty())
                .unwrap_or_else(|| panic!("{file}: {l} ends the page"));
            assert!(
                caption.contains("What to see:")
                    && (caption.contains("Fig. ") || caption.contains("Not a figure of the notes")),
                "{file}: {l} has no caption saying what to see and which figure of the notes"
            );
        }
    }
}
