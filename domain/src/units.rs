//! How angles are shown to people: degrees by default, since clinics measure range of motion in
//! degrees, or radians, the unit files and models use. Values stay in radians everywhere else;
//! only what is drawn or printed for a reader is converted.

use handscope_locale::Locale;

/// The unit angles are shown in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleUnit {
    /// Degrees, `°` (the default).
    #[default]
    Degrees,
    /// Radians, `rad`.
    Radians,
}

impl AngleUnit {
    /// Both units, the default first.
    pub const ALL: [AngleUnit; 2] = [AngleUnit::Degrees, AngleUnit::Radians];

    /// The value in this unit of an angle of `rad` radians.
    pub fn of_radians(self, rad: f64) -> f64 {
        match self {
            AngleUnit::Degrees => rad.to_degrees(),
            AngleUnit::Radians => rad,
        }
    }

    /// The unit's symbol in axis titles and values: `°` or `rad`.
    pub fn symbol(self) -> &'static str {
        match self {
            AngleUnit::Degrees => "°",
            AngleUnit::Radians => "rad",
        }
    }

    /// The name settings store: `degrees` or `radians`.
    pub fn name(self) -> &'static str {
        match self {
            AngleUnit::Degrees => "degrees",
            AngleUnit::Radians => "radians",
        }
    }

    /// The unit as a reader's setting names it, e.g. `degrees (°)`, `gradi (°)`.
    pub fn label(self, locale: Locale) -> String {
        let id = match self {
            AngleUnit::Degrees => "chart-unit-degrees",
            AngleUnit::Radians => "chart-unit-radians",
        };
        locale.t_args(id, &[("symbol", self.symbol().into())])
    }

    /// The unit's name in a sentence: `degrees`, `gradi`, `Grad`, …
    pub fn word(self, locale: Locale) -> String {
        locale.t(match self {
            AngleUnit::Degrees => "chart-unit-degrees-word",
            AngleUnit::Radians => "chart-unit-radians-word",
        })
    }

    /// The unit a stored name stands for.
    pub fn from_name(name: &str) -> Option<AngleUnit> {
        AngleUnit::ALL.into_iter().find(|unit| unit.name() == name)
    }

    /// Decimals that show an angle to about a tenth of a degree: 1 in degrees, 3 in radians.
    pub fn decimals(self) -> usize {
        match self {
            AngleUnit::Degrees => 1,
            AngleUnit::Radians => 3,
        }
    }

    /// `rad` radians written in this unit the locale's way, e.g. `14.3°`, `14,3°` or `0.250 rad`.
    pub fn format(self, locale: Locale, rad: f64) -> String {
        let value = locale.number(self.of_radians(rad), self.decimals());
        match self {
            AngleUnit::Degrees => format!("{value}°"),
            AngleUnit::Radians => format!("{value} rad"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_right_angle_reads_ninety_degrees_or_half_pi() {
        let right = std::f64::consts::FRAC_PI_2;
        assert_eq!(AngleUnit::default().format(Locale::En, right), "90.0°");
        assert_eq!(AngleUnit::Radians.format(Locale::En, right), "1.571 rad");
        assert_eq!(AngleUnit::Radians.format(Locale::De, right), "1,571 rad");
        assert_eq!(AngleUnit::Degrees.label(Locale::It), "gradi (°)");
        assert_eq!(AngleUnit::from_name("radians"), Some(AngleUnit::Radians));
        assert_eq!(AngleUnit::from_name("grad"), None);
    }
}
