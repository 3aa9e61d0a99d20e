//! `leadplan weights`: list the edges of a weights file, or draw one edge's table as a heat
//! map (the paper's Fig. 2b).

use super::{check_writable, print, write_output};
use crate::cli::WeightsArgs;
use crate::error::{Error, ExitCode};
use transition_graph::{SavedWeights, WeightError};

/// Runs `leadplan weights`.
pub fn run(args: &WeightsArgs) -> Result<ExitCode, Error> {
    let file = args.weights.display().to_string();
    let text = std::fs::read_to_string(&args.weights)
        .map_err(|e| Error::read("weights file", &args.weights, &e))?;
    let saved: SavedWeights = serde_json::from_str(&text).map_err(|e| {
        Error::json(
            "weights file",
            &file,
            &e,
            "give a file written by `leadplan solve <scene> --weights FILE`",
        )
    })?;
    // The tables are listed and drawn straight from the file: check their sizes against
    // their data first (a table claiming 200,000 x 200,000 cells must not be walked).
    saved.check().map_err(|e| Error::Malformed {
        what: "weights file",
        location: file.clone(),
        message: match e {
            WeightError::Load(inner) => inner.to_string(),
            other => other.to_string(),
        },
        fix: "give a file written by `leadplan solve <scene> --weights FILE`, unedited".to_string(),
    })?;
    let Some(edge_name) = &args.edge else {
        if args.output.is_some() {
            return Err(Error::Usage {
                message: "--output needs --edge: which edge's table to draw".to_string(),
                fix: format!("run `leadplan weights {file}` to list the edges"),
            });
        }
        let mut out = format!("{} edges in {file}:\n", saved.edges.len());
        for e in &saved.edges {
            let (lo, hi) = crate::svg::weights::range(e);
            out.push_str(&format!(
                "  {}->{}  {} x {} cells  weights {lo:.1} .. {hi:.1}\n",
                e.from, e.to, e.rows, e.cols
            ));
        }
        print(&out);
        return Ok(ExitCode::Success);
    };
    let Some(output) = &args.output else {
        return Err(Error::Usage {
            message: "--edge needs --output: where to write the heat map".to_string(),
            fix: "add -o weights.svg".to_string(),
        });
    };
    check_writable("heat map", output)?;
    let (from, to) = edge_name
        .split_once("->")
        .map(|(a, b)| (a.trim(), b.trim()))
        .ok_or_else(|| Error::Usage {
            message: format!("--edge '{edge_name}' is not of the form FROM->TO"),
            fix: "e.g. --edge \"Right_Bar1->Left_Bar2\"".to_string(),
        })?;
    let edge = saved
        .edges
        .iter()
        .find(|e| e.from == from && e.to == to)
        .ok_or_else(|| Error::Usage {
            message: format!("{file} has no edge {from}->{to}"),
            fix: format!("run `leadplan weights {file}` to list the edges"),
        })?;
    write_output("heat map", output, &crate::svg::weights::render(edge))?;
    Ok(ExitCode::Success)
}
