//! SI base-unit exponents of the unit strings used in the variable tables.
//!
//! A unit string is `numerator[/denominator]`, each a `.`-separated product of factors
//! `atom[exponent]` (e.g. `N.m.s2`, `m/s2`, `kg.m2`, `1/s`); the atoms are the one table
//! [`ATOMS`]. A unit with an unknown atom is an error, so a model cannot ship an undeclared unit.

/// Exponents of the SI base units (and rad) as in FMI 2.0 `BaseUnit`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

impl BaseUnit {
    const fn new(kg: i32, m: i32, s: i32, rad: i32) -> Self {
        BaseUnit {
            kg,
            m,
            s,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad,
        }
    }

    fn add(self, o: BaseUnit, sign: i32) -> BaseUnit {
        BaseUnit {
            kg: self.kg + sign * o.kg,
            m: self.m + sign * o.m,
            s: self.s + sign * o.s,
            a: self.a + sign * o.a,
            k: self.k + sign * o.k,
            mol: self.mol + sign * o.mol,
            cd: self.cd + sign * o.cd,
            rad: self.rad + sign * o.rad,
        }
    }

    fn pow(self, e: i32) -> BaseUnit {
        BaseUnit {
            kg: self.kg * e,
            m: self.m * e,
            s: self.s * e,
            a: self.a * e,
            k: self.k * e,
            mol: self.mol * e,
            cd: self.cd * e,
            rad: self.rad * e,
        }
    }

    /// Non-zero exponents as `BaseUnit` attributes, in schema order.
    pub fn attributes(&self) -> Vec<(&'static str, i32)> {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
        .into_iter()
        .filter(|&(_, e)| e != 0)
        .collect()
    }
}

/// The unit atoms and their base-unit exponents.
pub const ATOMS: &[(&str, BaseUnit)] = &[
    ("1", BaseUnit::new(0, 0, 0, 0)),
    ("kg", BaseUnit::new(1, 0, 0, 0)),
    ("m", BaseUnit::new(0, 1, 0, 0)),
    ("s", BaseUnit::new(0, 0, 1, 0)),
    ("rad", BaseUnit::new(0, 0, 0, 1)),
    ("N", BaseUnit::new(1, 1, -2, 0)),
    ("J", BaseUnit::new(1, 2, -2, 0)),
    ("W", BaseUnit::new(1, 2, -3, 0)),
    ("Hz", BaseUnit::new(0, 0, -1, 0)),
    ("Pa", BaseUnit::new(1, -1, -2, 0)),
];

fn factor(f: &str, unit: &str) -> Result<BaseUnit, String> {
    let split = f
        .char_indices()
        .skip(1)
        .find(|&(_, c)| c.is_ascii_digit() || c == '-')
        .map_or(f.len(), |(i, _)| i);
    let (atom, exp) = f.split_at(split);
    let exp: i32 = if exp.is_empty() {
        1
    } else {
        exp.parse()
            .map_err(|_| format!("unit {unit:?}: bad exponent in {f:?}"))?
    };
    ATOMS
        .iter()
        .find(|(a, _)| *a == atom)
        .map(|(_, b)| b.pow(exp))
        .ok_or_else(|| format!("unit {unit:?}: unknown unit {atom:?} (add it to units::ATOMS)"))
}

fn product(p: &str, unit: &str) -> Result<BaseUnit, String> {
    if p.is_empty() {
        return Err(format!("unit {unit:?}: empty factor"));
    }
    p.split('.').try_fold(BaseUnit::default(), |acc, f| {
        if f.is_empty() {
            Err(format!("unit {unit:?}: empty factor"))
        } else {
            Ok(acc.add(factor(f, unit)?, 1))
        }
    })
}

/// The base-unit exponents of `unit`.
pub fn base_unit(unit: &str) -> Result<BaseUnit, String> {
    let mut parts = unit.split('/');
    let num = product(parts.next().unwrap_or(""), unit)?;
    let den = match parts.next() {
        Some(d) => product(d, unit)?,
        None => BaseUnit::default(),
    };
    if parts.next().is_some() {
        return Err(format!("unit {unit:?}: more than one '/'"));
    }
    Ok(num.add(den, -1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn common_units() {
        assert_eq!(base_unit("N.m"), Ok(BaseUnit::new(1, 2, -2, 0)));
        assert_eq!(base_unit("m/s2"), Ok(BaseUnit::new(0, 1, -2, 0)));
        assert_eq!(base_unit("rad/s2"), Ok(BaseUnit::new(0, 0, -2, 1)));
        assert_eq!(base_unit("kg.m2"), Ok(BaseUnit::new(1, 2, 0, 0)));
        assert_eq!(base_unit("N.s/m"), Ok(BaseUnit::new(1, 0, -1, 0)));
        assert_eq!(base_unit("N.s2"), Ok(BaseUnit::new(1, 1, 0, 0)));
        assert_eq!(base_unit("N.m.s2"), Ok(BaseUnit::new(1, 2, 0, 0)));
        assert_eq!(base_unit("1/s"), Ok(BaseUnit::new(0, 0, -1, 0)));
        assert_eq!(base_unit("s-1"), Ok(BaseUnit::new(0, 0, -1, 0)));
        assert_eq!(base_unit("1"), Ok(BaseUnit::default()));
    }

    #[test]
    fn unknown_units_fail() {
        for u in ["", "furlong", "m//s", "m/s/s", "N..m", "mx2"] {
            assert!(base_unit(u).is_err(), "{u}");
        }
    }
}
