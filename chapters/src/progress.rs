//! Progress bars on stderr for runs that take more than a moment: collisions done, the rate and
//! the time left. Drawn only when stderr is a terminal (so never in tests, pipes or logs), and not
//! with `--quiet`.
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use std::fmt::Write;

/// A bar over `total` collisions, with their rate in millions per second; hidden when `quiet`.
pub fn collisions(total: u64, quiet: bool) -> ProgressBar {
    let bar = hidden_if(total, quiet);
    bar.set_style(
        ProgressStyle::with_template(
            "{wide_bar} {human_pos}/{human_len} collisions, {rate}, {eta} left",
        )
        .expect("a valid template")
        .with_key("rate", |state: &ProgressState, w: &mut dyn Write| {
            let _ = write!(w, "{:.2} M/s", state.per_sec() / 1e6);
        }),
    );
    bar
}

/// A bar over `total` pieces of a study (runs, stages, points), named by `unit`; hidden when
/// `quiet`.
pub fn steps(total: u64, unit: &str, quiet: bool) -> ProgressBar {
    let bar = hidden_if(total, quiet);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{wide_bar}} {{pos}}/{{len}} {unit}, {{elapsed}} so far, {{eta}} left"
        ))
        .expect("a valid template"),
    );
    bar
}

fn hidden_if(total: u64, quiet: bool) -> ProgressBar {
    let target = if quiet {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    };
    ProgressBar::with_draw_target(Some(total), target)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_quiet_bar_is_hidden_and_still_counts() {
        let bar = super::collisions(1000, true);
        assert!(bar.is_hidden());
        bar.inc(250);
        assert_eq!(bar.position(), 250);
        assert_eq!(bar.length(), Some(1000));
        let steps = super::steps(8, "runs", true);
        assert!(steps.is_hidden());
    }
}
