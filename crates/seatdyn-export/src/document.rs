//! The JSON export's content as a `Serialize` value (`export --format json`; docs/json.md,
//! "export"): names, units, parameters, the numeric `M, C, K, f_c`,
//! the state space and the symbolic entries. The front end picks the encoder.

use crate::{tables, Export, F_C_COLUMNS, F_C_COLUMN_UNITS, INPUT_NAMES, INPUT_UNITS};
use serde::ser::{Serialize, SerializeMap, Serializer};

/// Values by name, in order; serialises as a map.
#[derive(Clone, Debug)]
pub struct Named<T>(pub Vec<(String, T)>);

impl<T> FromIterator<(String, T)> for Named<T> {
    fn from_iter<I: IntoIterator<Item = (String, T)>>(it: I) -> Self {
        Named(it.into_iter().collect())
    }
}

impl<T: Serialize> Serialize for Named<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// One symbolic entry `Σ coef · param`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Term {
    pub param: String,
    pub coef: f64,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Entry {
    pub row: usize,
    pub col: usize,
    pub terms: Vec<Term>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Symbolic {
    pub rows: usize,
    pub cols: usize,
    pub entries: Vec<Entry>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct ParamOut {
    pub name: String,
    pub value: f64,
    pub default: f64,
    pub unit: &'static str,
    pub role: &'static str,
    pub description: String,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct StateSpace {
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "D")]
    pub d: Vec<Vec<f64>>,
    pub inputs: Vec<String>,
    pub states: Vec<String>,
    pub outputs: Vec<String>,
}

/// `export --format json` (docs/json.md, "export").
#[derive(Clone, Debug, serde::Serialize)]
pub struct Document {
    pub model: String,
    pub description: String,
    pub source: String,
    pub generator: String,
    pub convention: &'static str,
    pub dof: Vec<String>,
    pub dof_units: Vec<&'static str>,
    pub inputs: Vec<String>,
    pub input_units: Vec<&'static str>,
    pub f_c_columns: Vec<String>,
    pub f_c_column_units: Vec<&'static str>,
    pub states: Vec<String>,
    pub state_units: Vec<&'static str>,
    pub outputs: Vec<String>,
    pub output_units: Vec<&'static str>,
    pub params: Vec<ParamOut>,
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    pub f_c: Vec<Vec<f64>>,
    pub state_space: StateSpace,
    /// Each table's entry units, by table name (`M`, …, `state_space.D`).
    pub units: Named<Vec<Vec<String>>>,
    /// `M`, `C`, `K`, `f_c` as `Σ coef · param`.
    pub symbolic: Named<Symbolic>,
}

const CONVENTION: &str = "M q'' + C q' + K q = f_c [x0, z0, x0_dot, z0_dot]; x' = A x + B u, y = C x + D u; u = [x0, z0] (floor displacements); G = M^-1 f_c[:, x0_dot, z0_dot], x = [q; v], v = q' - G u; A = [[0, I], [-M^-1 K, -M^-1 C]], B = [[G], [M^-1 (f_c[:, x0, z0] - C G)]], D = 0";

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

fn strings(s: &[&str]) -> Vec<String> {
    s.iter().map(|s| s.to_string()).collect()
}

/// `M`, `C`, `K`, `f_c` as `Σ coef · param`, by name.
fn symbolic(e: &Export) -> Named<Symbolic> {
    let desc = e.desc();
    e.symbolic()
        .into_iter()
        .map(|(name, sym)| {
            let entries = sym
                .entries
                .iter()
                .map(|en| Entry {
                    row: en.row,
                    col: en.col,
                    terms: en
                        .terms
                        .iter()
                        .map(|(p, c)| Term {
                            param: desc.params[*p].name.clone(),
                            coef: *c,
                        })
                        .collect(),
                })
                .collect();
            let s = Symbolic {
                rows: sym.rows,
                cols: sym.cols,
                entries,
            };
            (name.to_string(), s)
        })
        .collect()
}

/// The JSON export's content.
pub fn document(e: &Export) -> Document {
    let desc = e.desc();
    let outputs = e.outputs();
    let tables = tables::tables(e);
    let table = |name: &str| {
        rows(
            &tables
                .iter()
                .find(|t| t.name == name)
                .expect("every table is built")
                .values,
        )
    };
    let units = tables
        .iter()
        .map(|t| (t.name.to_string(), t.units.clone()))
        .collect();
    let symbolic = symbolic(e);
    let out_names: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();
    Document {
        model: desc.name.clone(),
        description: desc.description.clone(),
        source: desc.source.clone(),
        generator: e.generator.clone(),
        convention: CONVENTION,
        dof: e.dof_names(),
        dof_units: e.state_units()[..e.n()].to_vec(),
        inputs: strings(&INPUT_NAMES),
        input_units: INPUT_UNITS.to_vec(),
        f_c_columns: strings(&F_C_COLUMNS),
        f_c_column_units: F_C_COLUMN_UNITS.to_vec(),
        states: e.state_names(),
        state_units: e.state_units(),
        outputs: out_names.clone(),
        output_units: outputs.iter().map(|o| o.unit).collect(),
        params: e
            .params()
            .map(|(p, v)| ParamOut {
                name: p.name.clone(),
                value: v,
                default: p.default,
                unit: p.role.si_unit(),
                role: p.role.describe(),
                description: p.description.clone(),
            })
            .collect(),
        m: table("M"),
        c: table("C"),
        k: table("K"),
        f_c: table("f_c"),
        state_space: StateSpace {
            a: table("state_space.A"),
            b: table("state_space.B"),
            c: table("state_space.C"),
            d: table("state_space.D"),
            inputs: strings(&INPUT_NAMES),
            states: e.state_names(),
            outputs: out_names,
        },
        units,
        symbolic,
    }
}
