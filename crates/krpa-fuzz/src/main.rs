//! `krpa-fuzz TARGET [--iterations N] [--seconds S] [--seed X] [--case-timeout S]`: runs a
//! campaign of one target (or `all`) and prints executions, time and crashes. Exit status 0
//! when no crash was found, 1 when one was, 2 on a usage error, 70 on a hang.

use krpa_fuzz::{CampaignOptions, Target};
use std::process::ExitCode;
use std::time::Duration;

fn usage(msg: &str) -> ExitCode {
    let names: Vec<&str> = Target::ALL.iter().map(|t| t.name()).collect();
    eprintln!(
        "krpa-fuzz: {msg}\nusage: krpa-fuzz TARGET|all [--iterations N] [--seconds S] [--seed X] [--case-timeout S]\ntargets: {}",
        names.join(", ")
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(target) = args.first() else {
        return usage("no target given");
    };
    let targets: Vec<Target> = if target == "all" {
        Target::ALL.to_vec()
    } else {
        match Target::from_name(target) {
            Some(t) => vec![t],
            None => return usage(&format!("unknown target {target:?}")),
        }
    };
    let mut options = CampaignOptions::new(0).iterations(u64::MAX).seconds(60.0);
    let mut rest = args[1..].iter();
    while let Some(flag) = rest.next() {
        let Some(value) = rest.next() else {
            return usage(&format!("{flag} needs a value"));
        };
        let number = value
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite() && *x >= 0.0);
        let Some(number) = number else {
            return usage(&format!("{flag} {value:?} is not a non-negative number"));
        };
        match flag.as_str() {
            "--iterations" => options.iterations = number as u64,
            "--seconds" => options.seconds = number,
            "--seed" => options.seed = number as u64,
            "--case-timeout" => options.case_timeout = Duration::from_secs_f64(number),
            _ => return usage(&format!("unknown option {flag:?}")),
        }
    }
    let mut crashed = false;
    for t in targets {
        let report = t.run(&options);
        println!("{report}");
        crashed |= !report.crashes.is_empty();
    }
    if crashed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}
