//! Tokens of single values of the description: roles, tags, laws, bounds, rows.

use super::lit;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use seatdyn_core::{InputKind, ParamRole, PartRole, SiteTag, WeightingClass};

pub(super) fn role(r: ParamRole) -> TokenStream {
    match r {
        ParamRole::Mass => quote!(ParamRole::Mass),
        ParamRole::Inertia => quote!(ParamRole::Inertia),
        ParamRole::TranslationalStiffness => quote!(ParamRole::TranslationalStiffness),
        ParamRole::TranslationalDamping => quote!(ParamRole::TranslationalDamping),
        ParamRole::RotationalStiffness => quote!(ParamRole::RotationalStiffness),
        ParamRole::RotationalDamping => quote!(ParamRole::RotationalDamping),
        ParamRole::Force => quote!(ParamRole::Force),
        ParamRole::Moment => quote!(ParamRole::Moment),
    }
}

/// A finite number, or `f64::INFINITY` with its sign (a stop without that side).
pub(super) fn bound(x: f64) -> TokenStream {
    if x == f64::INFINITY {
        quote!(f64::INFINITY)
    } else if x == f64::NEG_INFINITY {
        quote!(f64::NEG_INFINITY)
    } else if x < 0.0 {
        let a = lit(-x);
        quote!(-#a)
    } else {
        let a = lit(x);
        quote!(#a)
    }
}

/// One nonlinear law of an element, written with its full path so the generated `use`
/// lines of linear models do not change.
pub(super) fn law(l: &seatdyn_core::Term) -> TokenStream {
    use seatdyn_core::Term;
    let list = |v: &[f64]| {
        let items = v.iter().map(|x| bound(*x));
        quote!(vec![#(#items),*])
    };
    match l {
        Term::Stop {
            lower,
            upper,
            k,
            exponent,
            c,
        } => {
            let (lo, hi, e) = (bound(*lower), bound(*upper), bound(*exponent));
            let k = Literal::usize_unsuffixed(*k);
            let c = opt(*c);
            quote!(seatdyn_core::Term::Stop { lower: #lo, upper: #hi, k: #k, exponent: #e, c: #c })
        }
        Term::Friction {
            force,
            static_force,
            stribeck_velocity,
        } => {
            let f = Literal::usize_unsuffixed(*force);
            let s = opt(*static_force);
            let v = bound(*stribeck_velocity);
            quote!(seatdyn_core::Term::Friction { force: #f, static_force: #s, stribeck_velocity: #v })
        }
        Term::Curve { deflection, force } => {
            let (x, y) = (list(deflection), list(force));
            quote!(seatdyn_core::Term::Curve { deflection: #x, force: #y })
        }
        Term::DamperCurve { velocity, force } => {
            let (x, y) = (list(velocity), list(force));
            quote!(seatdyn_core::Term::DamperCurve { velocity: #x, force: #y })
        }
    }
}

pub(super) fn weighting(w: WeightingClass) -> TokenStream {
    let id = format_ident!(
        "{}",
        match w {
            WeightingClass::Wk => "Wk",
            WeightingClass::Wd => "Wd",
            WeightingClass::Wc => "Wc",
            WeightingClass::We => "We",
            WeightingClass::Wj => "Wj",
            WeightingClass::Wf => "Wf",
            WeightingClass::None => "None",
        }
    );
    quote!(WeightingClass::#id)
}

pub(super) fn part_role(r: PartRole) -> TokenStream {
    match r {
        PartRole::Occupant => quote!(PartRole::Occupant),
        PartRole::Seat => quote!(PartRole::Seat),
        PartRole::Vehicle => quote!(PartRole::Vehicle),
        PartRole::Unassigned => quote!(PartRole::Unassigned),
    }
}

pub(super) fn site_tag(t: SiteTag) -> TokenStream {
    match t {
        SiteTag::SeatPan => quote!(SiteTag::SeatPan),
        SiteTag::Backrest => quote!(SiteTag::Backrest),
        SiteTag::Feet => quote!(SiteTag::Feet),
        SiteTag::Head => quote!(SiteTag::Head),
        SiteTag::Floor => quote!(SiteTag::Floor),
    }
}

pub(super) fn opt_f64(o: Option<f64>) -> TokenStream {
    match o {
        Some(v) => {
            let v = lit(v);
            quote!(Some(#v))
        }
        None => quote!(None),
    }
}

pub(super) fn opt(o: Option<usize>) -> TokenStream {
    match o {
        Some(i) => {
            let i = Literal::usize_unsuffixed(i);
            quote!(Some(#i))
        }
        None => quote!(None),
    }
}

pub(super) fn sparse(row: &[(usize, f64)]) -> TokenStream {
    let items = row.iter().map(|(i, v)| {
        let i = Literal::usize_unsuffixed(*i);
        let v = lit(*v);
        quote!((#i, #v))
    });
    quote!(vec![#(#items),*])
}

pub(super) fn dense(row: &[f64]) -> TokenStream {
    let items = row.iter().map(|v| lit(*v));
    quote!(vec![#(#items),*])
}

pub(super) fn input_kind(k: InputKind) -> TokenStream {
    match k {
        InputKind::Displacement => quote!(InputKind::Displacement),
        InputKind::Rotation => quote!(InputKind::Rotation),
        InputKind::Force => quote!(InputKind::Force),
    }
}

pub(super) fn pair(p: [f64; 2]) -> TokenStream {
    let a = lit(p[0]);
    let b = lit(p[1]);
    quote!([#a, #b])
}
