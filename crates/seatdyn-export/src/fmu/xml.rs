//! `modelDescription.xml` (FMI 2.0): units, variables and the model structure.

use crate::{num, one_line, Export, INPUT_NAMES};
use std::fmt::Write;

/// Text as XML attribute content.
fn esc(s: &str) -> String {
    one_line(s)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// FMI unit name of a core unit (`kg m^2` → `kg.m2`) and its SI base-unit exponents
/// `(kg, m, s, rad)`.
pub fn fmi_unit(unit: &str) -> (String, [i8; 4]) {
    let name = unit.replace(' ', ".").replace('^', "");
    let dims = match unit {
        "kg" => [1, 0, 0, 0],
        "kg m^2" => [1, 2, 0, 0],
        "N/m" => [1, 0, -2, 0],
        "N s/m" => [1, 0, -1, 0],
        "N m/rad" => [1, 2, -2, -1],
        "N m s/rad" => [1, 2, -1, -1],
        "m" => [0, 1, 0, 0],
        "m/s" => [0, 1, -1, 0],
        "m/s2" => [0, 1, -2, 0],
        "rad" => [0, 0, 0, 1],
        "rad/s" => [0, 0, -1, 1],
        "rad/s2" => [0, 0, -2, 1],
        _ => [0, 0, 0, 0],
    };
    (name, dims)
}

/// One variable of the list, in value-reference order.
struct Var {
    name: String,
    causality: &'static str,
    variability: Option<&'static str>,
    initial: Option<&'static str>,
    start: Option<f64>,
    unit: String,
    derivative: Option<usize>,
    nominal: Option<f64>,
    description: String,
}

fn variables(e: &Export) -> Vec<Var> {
    let desc = e.desc();
    let n = e.n();
    let mut v: Vec<Var> = Vec::new();
    for (p, value) in e.params() {
        v.push(Var {
            name: p.name.clone(),
            causality: "parameter",
            variability: Some("tunable"),
            initial: Some("exact"),
            start: Some(value),
            unit: p.role.si_unit().to_string(),
            derivative: None,
            nominal: None,
            description: p.description.clone(),
        });
    }
    let what = ["fore-aft floor displacement", "vertical floor displacement"];
    for (k, name) in INPUT_NAMES.iter().enumerate() {
        v.push(Var {
            name: name.to_string(),
            causality: "input",
            variability: None,
            initial: None,
            start: Some(0.0),
            unit: crate::INPUT_UNITS[k].to_string(),
            derivative: None,
            nominal: None,
            description: what[k].to_string(),
        });
    }
    let states = e.state_names();
    let units = e.state_units();
    for (i, s) in states.iter().enumerate() {
        v.push(Var {
            name: s.clone(),
            causality: if i < n { "output" } else { "local" },
            variability: None,
            initial: Some("exact"),
            start: Some(0.0),
            unit: units[i].to_string(),
            derivative: None,
            nominal: Some(if i < n {
                super::NOMINAL_DISPLACEMENT
            } else {
                super::NOMINAL_RATE
            }),
            description: format!(
                "{} of body {}",
                if i < n {
                    "displacement"
                } else {
                    "velocity less the floor velocity's direct feed through dampers (v = q' - G u)"
                },
                desc.dofs[i % n].body
            ),
        });
    }
    let first_state = v.len() - 2 * n;
    for (i, s) in states.iter().enumerate() {
        let unit = if i < n {
            units[n + i].to_string()
        } else {
            format!("{}2", units[i])
        };
        v.push(Var {
            name: format!("der({s})"),
            causality: "local",
            variability: None,
            initial: None,
            start: None,
            unit,
            // 1-based index of the state in the variable list.
            derivative: Some(first_state + i + 1),
            nominal: None,
            description: String::new(),
        });
    }
    for o in e.outputs().into_iter().skip(n) {
        v.push(Var {
            name: o.name,
            causality: "output",
            variability: None,
            initial: None,
            start: None,
            unit: o.unit.to_string(),
            derivative: None,
            nominal: None,
            description: o.description,
        });
    }
    v
}

pub fn model_description(e: &Export, id: &str, guid: &str) -> String {
    let desc = e.desc();
    let vars = variables(e);
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{guid}\" description=\"{}\" generationTool=\"{}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        esc(&desc.name),
        esc(&desc.description),
        esc(&e.generator)
    );
    for (kind, extra) in [
        ("ModelExchange", ""),
        (
            "CoSimulation",
            " canHandleVariableCommunicationStepSize=\"true\"",
        ),
    ] {
        let _ = writeln!(
            s,
            "  <{kind} modelIdentifier=\"{id}\"{extra} canNotUseMemoryManagementFunctions=\"true\">\n    <SourceFiles>\n      <File name=\"{id}.c\"/>\n    </SourceFiles>\n  </{kind}>"
        );
    }
    let mut used: Vec<String> = Vec::new();
    for v in &vars {
        if !used.contains(&v.unit) {
            used.push(v.unit.clone());
        }
    }
    s.push_str("  <UnitDefinitions>\n");
    for u in &used {
        let (name, d) = fmi_unit(u);
        let mut base = String::new();
        for (k, sym) in d.iter().zip(["kg", "m", "s", "rad"]) {
            if *k != 0 {
                let _ = write!(base, " {sym}=\"{k}\"");
            }
        }
        let _ = writeln!(
            s,
            "    <Unit name=\"{name}\">\n      <BaseUnit{base}/>\n    </Unit>"
        );
    }
    s.push_str("  </UnitDefinitions>\n");
    s.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"10.0\" stepSize=\"0.001\"/>\n");
    s.push_str("  <ModelVariables>\n");
    for (k, v) in vars.iter().enumerate() {
        variable(&mut s, k, v);
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let index = |f: &dyn Fn(&Var) -> bool| -> Vec<usize> {
        vars.iter()
            .enumerate()
            .filter(|(_, v)| f(v))
            .map(|(i, _)| i + 1)
            .collect()
    };
    for i in index(&|v| v.causality == "output") {
        let _ = writeln!(s, "      <Unknown index=\"{i}\"/>");
    }
    s.push_str("    </Outputs>\n    <Derivatives>\n");
    for i in index(&|v| v.derivative.is_some()) {
        let _ = writeln!(s, "      <Unknown index=\"{i}\"/>");
    }
    s.push_str("    </Derivatives>\n    <InitialUnknowns>\n");
    for i in index(&|v| v.derivative.is_some() || (v.causality == "output" && v.initial.is_none()))
    {
        let _ = writeln!(s, "      <Unknown index=\"{i}\"/>");
    }
    s.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    s
}

fn variable(s: &mut String, k: usize, v: &Var) {
    let mut attrs = format!(
        "name=\"{}\" valueReference=\"{k}\" causality=\"{}\"",
        esc(&v.name),
        v.causality
    );
    if let Some(x) = v.variability {
        let _ = write!(attrs, " variability=\"{x}\"");
    }
    if let Some(x) = v.initial {
        let _ = write!(attrs, " initial=\"{x}\"");
    }
    if !v.description.is_empty() {
        let _ = write!(attrs, " description=\"{}\"", esc(&v.description));
    }
    let mut real = format!("unit=\"{}\"", fmi_unit(&v.unit).0);
    if let Some(x) = v.start {
        let _ = write!(real, " start=\"{}\"", num(x));
    }
    if let Some(x) = v.nominal {
        let _ = write!(real, " nominal=\"{}\"", num(x));
    }
    if let Some(d) = v.derivative {
        let _ = write!(real, " derivative=\"{d}\"");
    }
    let _ = writeln!(
        s,
        "    <ScalarVariable {attrs}>\n      <Real {real}/>\n    </ScalarVariable>"
    );
}
