//! Runs the analysis of a job file and prints a summary (a development aid;
//! the user-facing command is `funis analyze`).
use funis::analysis::analyze;
use funis::job::read_job;

fn main() {
    let path = std::env::args()
        .nth(1)
        .expect("usage: analyze_job JOB.toml");
    let job = read_job(std::path::Path::new(&path)).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let a = analyze(&job.task, &job.settings, None, &mut |_| true).expect("analysis");
    let v = a.paving.volumes();
    println!(
        "{:?} status {:?} counts {:?} inside {:.4} outside {:.4} undetermined {:.4} total {:.4} time {:.2}s",
        a.verdict, a.paving.status, a.paving.counts(), v.inside, v.outside, v.undetermined, v.total, a.paving.elapsed_s
    );
    if let Some(w) = a.witness {
        println!(
            "witness: {} {:?}",
            a.paving.constraint_names[w.constraint], w.region
        );
    }
}
