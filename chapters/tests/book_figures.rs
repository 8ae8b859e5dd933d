//! Every figure of the book is listed in book/figures.tsv with the command that makes it (which
//! book/regenerate-figures.sh runs), the binary exists, and every listed figure is in the book.

#[test]
fn every_figure_in_the_book_has_its_command() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let manifest = std::fs::read_to_string(format!("{root}/book/figures.tsv")).unwrap();
    let rows: Vec<Vec<&str>> = manifest
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect())
        .collect();
    assert!(
        rows.iter().all(|r| r.len() == 4),
        "four columns, `-` for no arguments"
    );
    // rows with figure `-` are runs that later rows read
    let listed: Vec<&str> = rows.iter().map(|r| r[0]).filter(|f| *f != "-").collect();
    let mut used = Vec::new();
    for entry in std::fs::read_dir(format!("{root}/book/src")).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap_or_default();
        for part in text.split("](figures/").skip(1) {
            used.push(part.split(')').next().unwrap().to_string());
        }
    }
    assert!(used.len() > 30);
    for figure in &used {
        assert!(
            listed.contains(&figure.as_str()),
            "{figure} is not in book/figures.tsv"
        );
    }
    for r in &rows {
        if r[0] != "-" {
            assert!(
                used.iter().any(|u| u == r[0]),
                "{} is listed but not in the book",
                r[0]
            );
            assert!(
                std::path::Path::new(&format!("{root}/book/src/figures/{}", r[0])).exists(),
                "{} is missing from book/src/figures",
                r[0]
            );
        }
        let bin = format!("{root}/chapters/src/bin/{}", r[1]);
        assert!(
            std::path::Path::new(&format!("{bin}.rs")).exists()
                || std::path::Path::new(&format!("{bin}/main.rs")).exists(),
            "no binary {}",
            r[1]
        );
    }
}
