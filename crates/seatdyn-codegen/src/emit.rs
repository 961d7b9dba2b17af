//! Token emission for one model module and for the registry.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use seatdyn_core::{DofKind, Element, ElementKind, Line, ModelDescription, ModelInput};
use seatdyn_derive::{Derived, SymMatrix};

mod values;
use values::*;

pub struct Module {
    /// Comment lines placed before the code (tokens cannot carry plain comments).
    pub preamble: String,
    pub tokens: TokenStream,
}

/// `case3-21` → `case3_21`.
pub fn module_name(model: &str) -> String {
    let mut s: String = model
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.chars().next().is_some_and(|c| c.is_ascii_digit()) {
        s.insert(0, 'm');
    }
    s
}

/// Full-precision float literal (shortest representation that round-trips).
pub(super) fn lit(x: f64) -> Literal {
    Literal::f64_unsuffixed(x)
}

/// `Σ coef · p.field` with exact coefficients; unit coefficients are written bare.
fn sum_expr(terms: &[(usize, f64)], desc: &ModelDescription) -> TokenStream {
    let mut out = TokenStream::new();
    for (k, (pi, c)) in terms.iter().enumerate() {
        let neg = *c < 0.0;
        let a = c.abs();
        // A force input's generalised force: a constant without a parameter.
        if *pi == seatdyn_derive::CONSTANT {
            let l = lit(a);
            out.extend(match (k, neg) {
                (0, false) => quote!(#l),
                (0, true) => quote!(-#l),
                (_, false) => quote!(+ #l),
                (_, true) => quote!(- #l),
            });
            continue;
        }
        let f = format_ident!("{}", desc.params[*pi].field);
        let term = if a == 1.0 {
            quote!(p.#f)
        } else {
            let l = lit(a);
            quote!(#l * p.#f)
        };
        out.extend(match (k, neg) {
            (0, false) => term,
            (0, true) => quote!(-#term),
            (_, false) => quote!(+ #term),
            (_, true) => quote!(- #term),
        });
    }
    out
}

fn matrix_fn(
    name: &str,
    doc: &str,
    m: &SymMatrix,
    desc: &ModelDescription,
    cols: TokenStream,
) -> TokenStream {
    let fname = format_ident!("{name}");
    let n = Literal::usize_unsuffixed(m.rows);
    let sets = m.entries.iter().map(|e| {
        let r = Literal::usize_unsuffixed(e.row);
        let c = Literal::usize_unsuffixed(e.col);
        let v = sum_expr(&e.terms, desc);
        quote!(m[(#r, #c)] = #v;)
    });
    let unused = if m.entries.is_empty() {
        quote!(let _ = p;)
    } else {
        quote!()
    };
    quote! {
        #[doc = #doc]
        pub fn #fname(p: &Params) -> SMatrix<f64, #n, #cols> {
            let mut m = SMatrix::<f64, #n, #cols>::zeros();
            #unused
            #(#sets)*
            m
        }
    }
}

/// The analysis data of a description: sites, limits, design variables, carried masses.
fn analysis_tokens(desc: &ModelDescription) -> [Vec<TokenStream>; 4] {
    let sites = desc
        .sites
        .iter()
        .map(|s| {
            let t = site_tag(s.tag);
            let b = &s.body;
            let pos = pair(s.position);
            let x = sparse(&s.x_row);
            let z = sparse(&s.z_row);
            let g = s.groups.iter();
            let (ix, iz) = (dense(&s.input_x), dense(&s.input_z));
            quote!(Site { tag: #t, body: #b.into(), position: #pos, x_row: #x, z_row: #z,
                input_x: #ix, input_z: #iz, groups: vec![#(#g.into()),*] })
        })
        .collect();
    let limits = desc
        .limits
        .iter()
        .map(|l| {
            let e = &l.element;
            let (s, t) = (opt_f64(l.static_m), opt_f64(l.travel_m));
            quote!(ElementLimit { element: #e.into(), static_m: #s, travel_m: #t })
        })
        .collect();
    let design = desc
        .design
        .iter()
        .map(|d| {
            let pn = &d.param;
            let (lo, hi) = (lit(d.lower), lit(d.upper));
            quote!(DesignBound { param: #pn.into(), lower: #lo, upper: #hi })
        })
        .collect();
    let carried = desc
        .carried
        .iter()
        .map(|c| {
            let (nm, pa) = (&c.name, &c.part);
            let r = part_role(c.part_role);
            let m = Literal::usize_unsuffixed(c.mass);
            let on = opt(c.carrier);
            quote!(CarriedMass { name: #nm.into(), part: #pa.into(), part_role: #r, mass: #m, carrier: #on })
        })
        .collect();
    [sites, limits, design, carried]
}

/// The declared inputs as `ModelInput` literals.
fn inputs_tokens(desc: &ModelDescription) -> Vec<TokenStream> {
    desc.inputs
        .iter()
        .map(|u| {
            let (nm, b) = (&u.name, &u.body);
            let k = input_kind(u.kind);
            let (axis, pos) = (pair(u.axis), pair(u.position));
            let f = sparse(&u.force_row);
            quote!(ModelInput { name: #nm.into(), kind: #k, body: #b.into(), axis: #axis,
                position: #pos, force_row: #f })
        })
        .collect()
}

/// The generated module of one model: constants, [`Params`], the four matrix functions
/// and `description()`.
pub fn model_module(d: &Derived, source: &str) -> Module {
    let desc = &d.description;
    let name = &desc.name;
    let n_lit = Literal::usize_unsuffixed(desc.n_dof());
    let np_lit = Literal::usize_unsuffixed(desc.params.len());
    let dof_names = desc.dofs.iter().map(|x| x.name.as_str());
    let param_names = desc.params.iter().map(|x| x.name.as_str());
    let params = params_struct(desc);
    let matrices = matrix_fns(d);
    let description = description_fn(desc);
    let columns = desc.input_columns();
    let n_cols = Literal::usize_unsuffixed(columns.len());
    let input_names = if desc.inputs == ModelInput::defaults() {
        quote!(seatdyn_core::INPUTS)
    } else {
        quote!([#(#columns),*])
    };
    let tokens = quote! {
        #![allow(clippy::all, clippy::pedantic)]

        use nalgebra::SMatrix;
        #[allow(unused_imports)]
        use seatdyn_core::{Body, CarriedMass, DesignBound, Dof, DofKind, Element, ElementKind, ElementLimit, InputKind, Line, ModelDescription, ModelInput, OutputPoint, Param, ParamRole, PartRole, Site, SiteTag, WeightingClass};

        /// Model name (the CLI's model argument).
        pub const NAME: &str = #name;
        /// Spec file this module was generated from.
        pub const SOURCE: &str = #source;
        /// Number of degrees of freedom.
        pub const N_DOF: usize = #n_lit;
        /// DOF names, in matrix order.
        pub const DOF_NAMES: [&str; #n_lit] = [#(#dof_names),*];
        /// Input names: the columns of [`input`] (the inputs, then their rates; `X0 = [x0, z0, ẋ0, ż0]` for a model that declares none).
        pub const INPUT_NAMES: [&str; #n_cols] = #input_names;
        /// Parameter names as written in the spec, in [`Params`] field order.
        pub const PARAM_NAMES: [&str; #np_lit] = [#(#param_names),*];

        #params

        #matrices

        #description
    };
    Module {
        preamble: format!(
            "// Generated by `cargo xtask codegen` from `{source}`. Do not edit: edit the spec\n\
             // and rerun `cargo xtask codegen` (CI runs `cargo xtask codegen --check`).\n\n\
             //! Model `{name}`: {}.\n//!\n\
             //! Exact coefficients from the spec's full-precision geometry; parameters stay\n\
             //! run-time inputs. See `seatdyn_core` for the element-table conventions.\n\n",
            desc.description
        ),
        tokens,
    }
}

/// `Params`: one `f64` field per parameter (documented with its role and unit), its
/// `Default` (the spec's values) and conversions to and from the runtime's vector.
fn params_struct(desc: &ModelDescription) -> TokenStream {
    let np = desc.params.len();
    let np_lit = Literal::usize_unsuffixed(np);
    let fields: Vec<_> = desc
        .params
        .iter()
        .map(|x| format_ident!("{}", x.field))
        .collect();
    let field_docs = desc.params.iter().map(|x| {
        let mut s = format!(
            " `{}`: {} [{}]",
            x.name,
            x.role.describe(),
            x.role.si_unit()
        );
        if !x.description.is_empty() {
            s.push_str(&format!(" — {}", x.description));
        }
        s
    });
    let defaults = desc.params.iter().map(|x| lit(x.default));
    let idx = (0..np).map(Literal::usize_unsuffixed);

    quote! {
        /// Physical parameters in SI units; `Default` gives the spec's values.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params {
            #( #[doc = #field_docs] pub #fields: f64, )*
        }

        impl Default for Params {
            fn default() -> Self {
                Params { #( #fields: #defaults, )* }
            }
        }

        impl Params {
            /// Values in [`PARAM_NAMES`] order (the runtime's parameter vector).
            pub fn to_vec(&self) -> Vec<f64> {
                vec![#(self.#fields),*]
            }

            /// From a vector in [`PARAM_NAMES`] order; `None` if its length is wrong.
            pub fn from_slice(v: &[f64]) -> Option<Self> {
                if v.len() != #np_lit {
                    return None;
                }
                Some(Params { #( #fields: v[#idx], )* })
            }

            /// Set a parameter by spec name; `false` if there is none of that name.
            pub fn set(&mut self, name: &str, value: f64) -> bool {
                match PARAM_NAMES.iter().position(|n| *n == name) {
                    Some(i) => {
                        let mut v = self.to_vec();
                        v[i] = value;
                        *self = Self::from_slice(&v).expect("length matches");
                        true
                    }
                    None => false,
                }
            }
        }

    }
}

/// `mass`, `damping`, `stiffness` and `input`: the symbolic matrices as functions of
/// [`Params`].
fn matrix_fns(d: &Derived) -> TokenStream {
    let desc = &d.description;
    let n_lit = Literal::usize_unsuffixed(desc.n_dof());
    let mass_doc = if desc.reduction.is_some() {
        " Mass matrix `M` = Tᵀ M_bodies T in the coordinates left by the ideal joints."
    } else {
        " Mass matrix `M` (DOFs at the body CGs, so diagonal)."
    };
    let mass = matrix_fn("mass", mass_doc, &d.mass, desc, quote!(#n_lit));
    let damping = matrix_fn(
        "damping",
        " Damping matrix `C` = Σ c r rᵀ over the element table.",
        &d.damping,
        desc,
        quote!(#n_lit),
    );
    let stiffness = matrix_fn(
        "stiffness",
        " Stiffness matrix `K` = Σ k r rᵀ over the element table.",
        &d.stiffness,
        desc,
        quote!(#n_lit),
    );
    let cols = Literal::usize_unsuffixed(d.input.cols);
    let input = matrix_fn(
        "input",
        " Input matrix `f_c` (columns [`INPUT_NAMES`]): `M q̈ + C q̇ + K q = f_c X0`.",
        &d.input,
        desc,
        quote!(#cols),
    );

    quote! {
        #mass
        #damping
        #stiffness
        #input
    }
}

fn dof_tokens(x: &seatdyn_core::Dof) -> TokenStream {
    let nm = &x.name;
    let b = &x.body;
    let k = match x.kind {
        DofKind::X => quote!(DofKind::X),
        DofKind::Z => quote!(DofKind::Z),
        DofKind::Theta => quote!(DofKind::Theta),
    };
    quote!(Dof { name: #nm.into(), body: #b.into(), kind: #k })
}

/// One element of the table (or a joint condition of the reduction) as a literal.
fn element_tokens(e: &Element) -> TokenStream {
    let (nm, g, pa) = (&e.name, &e.group, &e.part);
    let kind = match e.kind {
        ElementKind::Translational => quote!(ElementKind::Translational),
        ElementKind::Rotational => quote!(ElementKind::Rotational),
    };
    let axis = pair(e.axis);
    let k = opt(e.law.k);
    let c = opt(e.law.c);
    let w = weighting(e.weighting);
    let r = sparse(&e.dof_row);
    let s = dense(&e.input_row);
    let (b0, b1) = (&e.bodies[0], &e.bodies[1]);
    let pr = part_role(e.part_role);
    let ends = e.ends.map(pair);
    let normal = e.normal;
    let laws = e.terms().iter().map(law);
    let line = match e.line {
        Line::World => quote!(Line::World),
        Line::WithTo => quote!(Line::WithTo),
        Line::EndToEnd => quote!(Line::EndToEnd),
    };
    quote!(Element { name: #nm.into(), group: #g.into(), part: #pa.into(), part_role: #pr, kind: #kind, axis: #axis,
        weighting: #w, dof_row: #r, input_row: #s,
        bodies: [#b0.into(), #b1.into()], ends: [#(#ends),*], line: #line, normal: #normal,
        law: seatdyn_core::Law { k: #k, c: #c, terms: vec![#(#laws),*] } })
}

/// `description()`: the runtime description with the element table, as literals.
fn description_fn(desc: &ModelDescription) -> TokenStream {
    let dofs = desc.dofs.iter().map(dof_tokens);
    let reduction = match &desc.reduction {
        None => quote!(None),
        Some(r) => {
            let full = r.full_dofs.iter().map(dof_tokens);
            let t = r.t.iter().map(|row| sparse(row));
            let joints = r.joints.iter().map(element_tokens);
            quote!(Some(seatdyn_core::Reduction {
                full_dofs: vec![#(#full),*],
                t: vec![#(#t),*],
                joints: vec![#(#joints),*]
            }))
        }
    };
    let params = desc.params.iter().map(|x| {
        let (nm, f, pa, de) = (&x.name, &x.field, &x.part, &x.description);
        let r = role(x.role);
        let pr = part_role(x.part_role);
        let v = lit(x.default);
        quote!(Param { name: #nm.into(), field: #f.into(), role: #r, default: #v, part: #pa.into(), part_role: #pr, description: #de.into() })
    });
    let bodies = desc.bodies.iter().map(|b| {
        let (nm, pa) = (&b.name, &b.part);
        let cg = pair(b.cg);
        let m = Literal::usize_unsuffixed(b.mass);
        let i = opt(b.inertia);
        let ds = b.dofs.iter().map(|x| opt(*x));
        let pr = part_role(b.part_role);
        quote!(Body { name: #nm.into(), part: #pa.into(), part_role: #pr, cg: #cg, mass: #m, inertia: #i, dofs: [#(#ds),*] })
    });
    let elements = desc.elements.iter().map(element_tokens);
    let points = desc.points.iter().map(|p| {
        let (nm, b) = (&p.name, &p.body);
        let pos = pair(p.position);
        let x = sparse(&p.x_row);
        let z = sparse(&p.z_row);
        quote!(OutputPoint { name: #nm.into(), body: #b.into(), position: #pos, x_row: #x, z_row: #z })
    });

    let [sites, limits, design, carried] = analysis_tokens(desc);
    let inputs = inputs_tokens(desc);
    let description = &desc.description;
    let gravity = desc.gravity;
    quote! {
        /// The runtime description: DOFs, parameters, bodies, element table, output points,
        /// measurement sites, limits, design variables and carried masses.
        pub fn description() -> ModelDescription {
            ModelDescription {
                name: NAME.into(),
                description: #description.into(),
                source: SOURCE.into(),
                dofs: vec![#(#dofs),*],
                params: vec![#(#params),*],
                bodies: vec![#(#bodies),*],
                elements: vec![#(#elements),*],
                points: vec![#(#points),*],
                sites: vec![#(#sites),*],
                limits: vec![#(#limits),*],
                design: vec![#(#design),*],
                carried: vec![#(#carried),*],
                gravity: #gravity,
                operating_point: None,
                reduction: #reduction,
                inputs: vec![#(#inputs),*],
            }
        }
    }
}

/// `mod.rs`: one module per model and the registry of built-in models.
pub fn registry(models: &[(String, String)]) -> Module {
    let mods = models.iter().map(|(_, m)| format_ident!("{m}"));
    let entries = models.iter().map(|(n, m)| {
        let id = format_ident!("{m}");
        quote!((#n, #id::description))
    });
    let tokens = quote! {
        //! Built-in models, one module per spec in `model-spec/models/`.

        #(pub mod #mods;)*

        /// Builds the description of one built-in model.
        pub type Constructor = fn() -> seatdyn_core::ModelDescription;

        /// `(model name, description constructor)` for every built-in model.
        pub const MODELS: &[(&str, Constructor)] = &[#(#entries),*];
    };
    Module {
        preamble: "// Generated by `cargo xtask codegen`. Do not edit.\n\n".into(),
        tokens,
    }
}
