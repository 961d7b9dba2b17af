//! `seatdyn frf`: its options; the computation and output are `analysis::frf`.

use crate::ModelArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Input: one of the model's inputs by name (`matrices` lists them); x0 (fore-aft floor
    /// motion) or z0 (vertical) move every ground rigidly.
    #[arg(long, default_value = "z0")]
    input: String,
    /// Frequency grid in Hz within [0.01, 10000], at most 100000 points: START:STOP:STEP,
    /// log:START:STOP:N (N log-spaced points) or a list F1,F2,...
    #[arg(long, default_value = "0.5:20:0.5")]
    freq: String,
    /// The response as JSON (docs/json.md, `frf`): the complex response of every DOF per frequency.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// CSV: freq_hz, then per DOF <dof>_mag and <dof>_phase_deg (_rad_m on rotations).
    #[arg(long)]
    csv: bool,
    /// With --csv: real and imaginary parts (<dof>_re, <dof>_im) instead.
    #[arg(long, requires = "csv")]
    complex: bool,
    /// With --csv: only these DOFs, a comma list (default: all).
    #[arg(long, requires = "csv")]
    dofs: Option<String>,
}

pub fn main(a: &Args) -> Result<(), String> {
    seatdyn_app::excitation::one_input("frf", &a.input)?;
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let fmt = crate::analysis::FrfFormat {
        json: a.json,
        csv: a.csv,
        complex: a.complex,
        dofs: a.dofs.as_deref(),
    };
    crate::analysis::frf(&l, &a.input, &a.freq, &fmt)
}
