//! The command line's grammar: every subcommand, its options and their help (clap derive).
//! What each command does is in `main.rs`'s dispatch and the `*_cmd` modules.

use crate::*;
use clap::{Parser, Subcommand};

const ABOUT: &str =
    "How much vibration reaches each part of a seated driver, how much power the body absorbs, \
and which seat stiffness and damping minimise it (Kumbhar 2013, corrected).";

const EXAMPLES: &str = "Examples:
  seatdyn report --out report            # every table and figure of thesis chapters 3-5
  seatdyn models                         # the built-in models (thesis cases, literature occupants)
  seatdyn matrices case3-21 --json
  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json
  seatdyn modes case2-0
  seatdyn tf case3-21 --input z0 --output z4 --json
  seatdyn statics case3-21               # the equilibrium under gravity; --gravity on any command
  seatdyn power case3-21 --excitation acceleration:1 --weighted
  seatdyn matrices model-spec/models/case2-0.yaml --param K_cv1=15000 --json
  seatdyn export case3-21 --format fmu --out case3_21.fmu   # also matlab, python, json, csv
  seatdyn sweep case3-21 --samples 100000 --excitation acceleration:1 --weighted

--input names what moves (x0, z0 or a model's named inputs), --excitation how, in SI:
see `seatdyn power --help` (or docs/cli.md) for the grammar.";

#[derive(Parser)]
#[command(name = "seatdyn", version, about = ABOUT, after_help = EXAMPLES)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
    /// Linearise about the static equilibrium under gravity (9.80665 m/s^2 on every body)
    /// instead of the drawn, unloaded reference (the thesis's convention); any model command.
    /// `optimize` and `sweep` linearise once, about the starting parameters' equilibrium,
    /// and keep it for every design (said in their output as `linearised_about`).
    #[arg(long, global = true)]
    pub(crate) gravity: bool,
}

/// The excitation grammar, printed after the examples of every command that drives a model
/// (docs/cli.md says the same).
pub(crate) const GRAMMAR: &str = "\
What moves is --input NAME[,NAME...] (x0, z0 or the model's named inputs; `matrices` lists
them); how it moves is --excitation KIND:ARGS, in SI (a command names the kinds it takes):
  displacement:0.005        tone amplitude (peak) in m; per axis x0,z0: displacement:0,0.005
  acceleration:1            tone amplitude (peak) in m/s^2; per axis: acceleration:0,1
  sine:2:1.5                one sine of floor acceleration, 1.5 m/s^2 at 2 Hz
  white:0.1                 white floor-acceleration PSD, (m/s^2)^2/Hz
  road:C:60                 ISO 8608 class C road at 60 km/h; road:my-road.csv:60 reads a
                            road-profile PSD (n_cycles_per_m,G_d_m3)
  record:floor.csv          measured floor acceleration (time_s, az_m_s2 [, ax_m_s2])
  psd:floor-psd.csv         floor-acceleration PSD, CSV f_hz,psd_m2_s4_per_hz
  class:EM6                 a seat-test input class (EN ISO 7096, EN 13490, ISO 5007)
  z_front=white:0.1         one named input's own excitation (repeat --excitation)
Old spellings (--input displacement:..., --spectrum, --road/--speed-kmh, --floor-accel,
--road-psd, --axis, --also-input, --also-road, --limit ...:static=MM) work for this
release with a note on stderr.";

/// What moves (`--input NAME,…`) and how (`--excitation KIND:ARGS`): flatten into any
/// command that drives a model and call [`ExcitationArgs::drive`] with what it accepts.
#[derive(clap::Args, Clone, Debug, Default)]
pub(crate) struct ExcitationArgs {
    /// What moves: the model's inputs by name, NAME[,NAME...] (x0, z0 or its named inputs).
    #[arg(long = "input", value_name = "NAME[,NAME...]")]
    pub(crate) input: Vec<String>,
    /// How it moves, in SI: KIND:ARGS, or NAME=KIND:ARGS for one input (repeatable); the
    /// kinds are listed below.
    #[arg(long = "excitation", value_name = "KIND:ARGS")]
    pub(crate) excitation: Vec<String>,
}

impl ExcitationArgs {
    /// The parsed drive; the notes of old spellings are printed on stderr.
    pub(crate) fn drive(
        &self,
        accepts: &seatdyn_app::excitation::Accepts,
    ) -> Result<seatdyn_app::excitation::Drive, String> {
        let mut notes = Vec::new();
        let d =
            seatdyn_app::excitation::from_cli(&self.input, &self.excitation, accepts, &mut notes);
        print_notes(&notes);
        Ok(d?)
    }
}

/// The deprecation notes of old spellings, on stderr (never in `--json` stdout).
pub(crate) fn print_notes(notes: &[String]) {
    for n in notes {
        eprintln!("{n}");
    }
}

/// A command's examples, what it takes, and the grammar.
fn with_grammar(examples: &str, takes: &str) -> String {
    format!("{examples}\n\n{takes}\n\n{GRAMMAR}")
}

fn optimize_help() -> String {
    format!(
        "Examples:
  seatdyn optimize case3-21 --excitation acceleration:1 --json
  seatdyn optimize case2-21 --excitation displacement:0.005 --unconstrained --seed 7
  seatdyn optimize case3-21 --limit suspension.sv1:static_m=0.06 --vary K_sv1=2000:20000
  seatdyn optimize case3-21 --excitation acceleration:1 --pareto --json
  seatdyn optimize case3-21 --excitation acceleration:1 --occupants p5,p50,p95 --robust worst
  seatdyn optimize case2-21 --excitation acceleration:1 --also-excitation displacement:0.005 --robust mean
  seatdyn optimize model-spec/examples/case2-21-on-quarter-car.yaml --excitation acceleration:1 --also-excitation road:C:60 --robust mean

optimize takes displacement and acceleration (a tone amplitude per tone, default
displacement:0.005).

{GRAMMAR}"
    )
}

/// Arguments naming a model and its parameter overrides.
#[derive(clap::Args)]
pub(crate) struct ModelArgs {
    /// Built-in model name (`seatdyn models` lists them) or a model spec file.
    pub(crate) model: String,
    /// Override a parameter, SI units (repeatable), e.g. --param K_cv1=15000.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub(crate) params: Vec<String>,
}

#[derive(Subcommand)]
pub(crate) enum Command {
    /// Static equilibrium under gravity: displacement of every DOF, deflection and force of
    /// every element, warnings for contacts that pull and implausible postures.
    #[command(
        after_help = "Examples:\n  seatdyn statics case3-21\n  seatdyn statics case1-0 --json"
    )]
    Statics {
        #[command(flatten)]
        model: ModelArgs,
        /// JSON: q_static (DOF -> m or rad), elements (deflection, force, line, pulling), warnings.
        #[arg(long)]
        json: bool,
    },
    /// List the built-in models: DOFs, part roles, measurement sites, design variables.
    Models {
        /// The models as JSON: name, description, DOFs, part roles, sites, design variables.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV: name, dof, roles, sites, design_variables (lists joined by ;), description.
        #[arg(long)]
        csv: bool,
    },
    /// The driver on a real road: ISO 8608 road class at a speed, a vehicle under the seat,
    /// ISO 2631-1 comfort and health evaluation, EU 2002/44/EC values, absorbed power.
    #[command(after_help = crate::ride_cmd::after_help())]
    Ride(ride_cmd::Args),
    /// Every table and figure of thesis chapters 3-5 (or, with --model, the report of any
    /// one model): HTML, figures as SVG, PNG and CSV (PNG only with the `png`
    /// feature), tables as CSV.
    #[command(
        after_help = "Examples:\n  seatdyn report --out report && xdg-open report/index.html\n  seatdyn report --list-files    # every file the report writes, one path per line\n  seatdyn report --model boileau-rakheja4-suspension --out br4\n\nPNG copies of the figures need the `png` cargo feature (off by default: build with --features png); without it the report writes SVG, CSV and HTML only."
    )]
    Report {
        /// Output folder: new, empty or a previous report (replaced whole when the run
        /// completes; an interrupted run leaves `.DIR.partial-PID` beside it).
        #[arg(long, default_value = "report")]
        out: std::path::PathBuf,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        /// Print every file the report writes (relative to --out, one per line) and exit.
        #[arg(long)]
        list_files: bool,
        /// The report of one model (built-in name or spec file) instead of the thesis
        /// report: transmissibility, biodynamics, power, modes, ride and, where the spec
        /// declares design variables, the optimum seat.
        #[arg(long)]
        model: Option<String>,
    },
    /// Seat stiffness and damping minimising the weighted absorbed power (thesis ch. 5),
    /// within sag and travel limits unless --unconstrained.
    #[command(
        after_help = optimize_help()
    )]
    Optimize {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        drive: ExcitationArgs,
        /// Bounds only (the thesis's problem): no sag or travel limits.
        #[arg(long)]
        unconstrained: bool,
        /// Random seed (same seed, same result, bit for bit).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Independent runs (1 to 1000) with seeds SEED, SEED+1, …; the best feasible one is reported.
        #[arg(long, default_value_t = 1)]
        restarts: u64,
        /// DE population: 0 (8 × the number of variables, at least 24) or 4 to 10000.
        #[arg(long, default_value_t = 0)]
        population: usize,
        /// Maximum DE generations, 1 to 100000.
        #[arg(long, default_value_t = 300)]
        generations: usize,
        /// Change a limit, in metres: ELEMENT:static_m=M (the sag under gravity) or
        /// ELEMENT:travel_m=M, M in [0, 1) (0 removes it; repeatable), e.g.
        /// suspension.sv1:static_m=0.06. The old ELEMENT:static=MM (millimetres) is deprecated.
        #[arg(long = "limit", value_name = "ELEMENT:KIND_M=M")]
        limits: Vec<String>,
        /// Design variable and bounds NAME=LOWER:UPPER in SI (repeatable; default: thesis Tables 5.1/5.2).
        #[arg(long = "vary", value_name = "NAME=LO:HI")]
        vary: Vec<String>,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        /// The optimum as JSON (docs/json.md, `optimize`): parameters, objective, limits, sensitivities.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        extra: optimize_cmd::Extra,
    },
    /// Frequency response of every DOF to a unit input (complex; m/m for floor motion).
    #[command(
        after_help = with_grammar("Examples:\n  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json\n  seatdyn frf case3-21 --freq log:0.5:80:200 --csv --dofs z_st,z4 > frf.csv\n  seatdyn frf case1-21 --freq 1,2,4,8 --csv --complex\n  seatdyn frf model-spec/examples/half-car-seat.yaml --input z_rear", "frf is the response to a unit input: --input names it; it takes no --excitation.")
    )]
    Frf(frf_cmd::Args),
    /// Evaluate many seat designs (Latin hypercube, Sobol or grid over the design
    /// variables) on every core: the best one, and every design as CSV.
    #[command(
        after_help = "Examples:\n  seatdyn sweep case3-21 --samples 1000000 --excitation acceleration:1 --weighted --json --quiet\n  seatdyn sweep case3-21 --design sobol --samples 4096 --out designs.csv\n  seatdyn sweep case3-21 --samples 1000000 --unconstrained --quiet\n  seatdyn sweep case2-21 --vary K_cv1=5000:50000:20 --vary C_cv1=100:2000:20 --weighted"
    )]
    Sweep(sweep_cmd::Args),
    /// Apparent mass, driving-point impedance and seat-to-head transmissibility at the
    /// spec's seat pan and head (per axis, magnitude and phase).
    #[command(after_help = "Examples:
  seatdyn bio case1-21 --freq 0.5:20:0.5
  seatdyn bio boileau-rakheja4-hard --json
  seatdyn bio case3-21 --csv > bio.csv")]
    Bio {
        #[command(flatten)]
        model: ModelArgs,
        /// Frequency grid in Hz: START:STOP:STEP, log:START:STOP:N or F1,F2,...
        #[arg(long, default_value = "0.5:20:0.5")]
        freq: String,
        /// The biodynamic responses as JSON (docs/json.md, `bio`): apparent mass, impedance, STHT.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV with ASCII headers and units (magnitude and phase per quantity).
        #[arg(long)]
        csv: bool,
    },
    /// A model's biodynamic curve against measured or published targets (ISO 5982 STHT):
    /// normalised r.m.s. errors, peak frequency and value, an overlay figure.
    #[command(after_help = "Examples:
  seatdyn compare case1-21 --target iso5982-stht
  seatdyn compare boileau-rakheja4-hard --target measured.csv --figure overlay.svg --json")]
    Compare(compare_cmd::Args),
    /// Identify parameters from target curves: global start (differential evolution), then
    /// Levenberg-Marquardt on exact gradients; 95 % intervals, correlations, warnings.
    #[command(after_help = "Examples:
  seatdyn fit case1-21 --target iso5982-stht --vary K_v1 --vary C_v1 --vary K_4 --json
  seatdyn fit wei-griffin2-hard --target apms.csv --target stht.csv --weight 1 --weight 2
  seatdyn fit case1-21 --target iso5982-stht --write-edit case1-21-fit.yaml")]
    Fit(fit_cmd::Args),
    /// A model with nonlinear laws (end-stops, friction, measured curves) in the time domain,
    /// from its static equilibrium under gravity: ISO 2631-1 figures, SEAT, absorbed power,
    /// peak travel, stop and stick-slip events.
    #[command(after_help = "Examples:
  seatdyn simulate model-spec/examples/suspension-endstops.yaml --excitation sine:2:1.5 --duration-s 10
  seatdyn simulate model-spec/examples/suspension-endstops.yaml --excitation road:C:60 --duration-s 60 --json
  seatdyn simulate case3-21 --excitation record:examples/records/cab-floor.csv --duration-s 30 --history h.csv")]
    Simulate(simulate_cmd::Args),
    /// The virtual seat-test lab: the ISO 10326-1 procedure of EN ISO 7096 / EN 13490 /
    /// ISO 5007 on a model — an input class synthesised and checked, light and heavy test
    /// persons, three runs each, SEAT and the corrected seat value, the damping test with a
    /// 75 kg inert mass, ISO 2631-5 spinal dose, pass/fail against your own limits.
    #[command(after_help = with_grammar("Examples:
  seatdyn seat-test case3-21 --excitation class:EM6
  seatdyn seat-test case3-21 --excitation class:EM6 --persons 55,98 --runs 3 --seed 1 --json
  seatdyn seat-test model-spec/examples/suspension-endstops.yaml --class EM3 --limits examples/seat-test/limits-example.yaml
  seatdyn seat-test case3-21 --excitation class:EM6 --occupant coermann1 --write-input em6.csv --report sheet

seat_value is a ratio (1.0 = 100 %); a person of the occupant model's own mass is the model
unchanged. No acceptance limits ship: --limits FILE.yaml gives yours, e.g.
  EM6: {seat_value: 0.9, damping_transmissibility: 1.5}", "seat-test takes class (--class NAME says the same)."))]
    SeatTest(seat_test_cmd::Args),
    /// A measured acceleration record (CSV: time_s, ax_m_s2, ay_m_s2, az_m_s2) evaluated per
    /// ISO 2631-1: weighted r.m.s., MTVV, VDV, crest factor, vector sum, A(8), health
    /// caution zone, comfort, MSDV.
    #[command(after_help = "Examples:
  seatdyn iso2631 drive.csv --axis z --json
  seatdyn iso2631 backrest.csv --site backrest
  seatdyn iso2631 drive.csv --csv > drive-iso2631.csv")]
    Iso2631 {
        /// CSV with a header naming its columns and units: time_s, then any of ax_m_s2,
        /// ay_m_s2, az_m_s2 (or ax_g, ay_g, az_g).
        record: String,
        /// Axis whose metrics head the output: x, y or z.
        #[arg(long, default_value = "z")]
        axis: String,
        /// Where the record was measured: seat, backrest or feet (sets weightings and factors).
        #[arg(long, default_value = "seat")]
        site: String,
        /// Daily exposure (h) for A(8) and the health guidance caution zone.
        #[arg(long, default_value_t = 8.0)]
        exposure_h: f64,
        /// The evaluation as JSON (docs/json.md, `iso2631`): a_w, VDV, MTVV, crest factor per axis, A(8).
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV `quantity,value`: every number of the JSON, named by its path.
        #[arg(long)]
        csv: bool,
    },
    /// Undamped natural frequencies and damped poles (frequency, damping ratio).
    #[command(
        after_help = "Examples:\n  seatdyn modes case2-0 --json\n  seatdyn modes case3-21 --csv --damped"
    )]
    Modes {
        #[command(flatten)]
        model: ModelArgs,
        /// The modes as JSON (docs/json.md, `modes`): undamped frequencies, damped poles.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV of the undamped modes: mode, freq_hz, dominant_dof, energy_share.
        #[arg(long)]
        csv: bool,
        /// With --csv: the damped poles instead (pole, re_1_s, im_rad_s, freq_hz, damped_hz,
        /// zeta, real, dominant_dof).
        #[arg(long, requires = "csv")]
        damped: bool,
    },
    /// Absorbed power of the occupant: the thesis's tone sum (chapter 4; x0 and z0 applied
    /// independently) or, with a random --excitation, the mean power for a random floor motion.
    #[command(after_help = crate::power_cmd::after_help())]
    Power(power_cmd::Args),
    /// Write the model for another tool, parameters kept symbolic with the spec's defaults (or
    /// the --param values): Octave/MATLAB function files, a numpy Python module, an FMI 2.0
    /// FMU (model exchange and co-simulation; needs a C compiler, `cc` or $CC), or the
    /// matrices and state space with names and units as JSON or long-format CSV.
    #[command(after_help = "Examples:
  seatdyn export case3-21 --format matlab --out octave/      # case3_21_matrices.m, case3_21_state_space.m, case3_21_params.m
  seatdyn export case3-21 --format python --out case3_21.py  # matrices(**params), state_space(**params), DOF_NAMES, PARAMS
  seatdyn export case3-21 --format fmu --out case3_21.fmu    # FMI 2.0, inputs x0 z0 (floor displacements), outputs every DOF and every site that moves with them (a site on the floor is the input itself)
  seatdyn export case3-21 --format json --out -              # names, units, M C K f_c, A B C D, symbolic entries
  seatdyn export case3-21 --format csv --out case3_21.csv    # matrix,row,col,row_name,col_name,value,unit")]
    Export {
        #[command(flatten)]
        model: ModelArgs,
        /// matlab, python, fmu, json or csv.
        #[arg(long)]
        format: String,
        /// A folder for matlab; a file (or a folder, for the default name `<model>.<ext>`)
        /// for the others; `-` writes python, json or csv to stdout.
        #[arg(long)]
        out: std::path::PathBuf,
    },
    /// Transfer function of one floor input to one output: poles, transmission zeros (from
    /// the system pencil) and gain, H(s) = k prod(s - z) / prod(s - p), SI, s in rad/s.
    #[command(after_help = with_grammar("Examples:
  seatdyn tf case3-21 --input z0 --output z4 --json
  seatdyn tf case3-21 --input z0 --output seat_pan.z --coefficients
  seatdyn tf case1-21 --input x0 --output head.x", "tf is a transfer function of one input: --input names it; it takes no --excitation."))]
    Tf(tf_cmd::Args),
    /// Print M, C, K and f_c (SI units; rows follow the DOFs, f_c columns x0, z0, x0_dot, z0_dot).
    #[command(after_help = "Example:\n  seatdyn matrices case3-21 --param K_sv1=4000 --json")]
    Matrices {
        #[command(flatten)]
        model: ModelArgs,
        /// JSON on stdout.
        #[arg(long)]
        json: bool,
    },
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    /// Every option and argument of every command says what it is in `--help` (issue 26:
    /// `--json` had no help text in twelve commands); hidden deprecated spellings excepted.
    #[test]
    fn every_option_of_every_command_has_help_text() {
        let cli = Cli::command();
        let mut bare = Vec::new();
        for cmd in cli.get_subcommands() {
            for arg in cmd.get_arguments() {
                let id = arg.get_id().as_str();
                if arg.is_hide_set() || id == "help" || id == "version" {
                    continue;
                }
                let said = arg
                    .get_help()
                    .is_some_and(|h| !h.to_string().trim().is_empty())
                    || arg
                        .get_long_help()
                        .is_some_and(|h| !h.to_string().trim().is_empty());
                if !said {
                    bare.push(format!("seatdyn {} --{id}", cmd.get_name()));
                }
            }
        }
        assert!(bare.is_empty(), "options without help text: {bare:?}");
    }
}
