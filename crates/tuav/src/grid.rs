//! Parameter grids: `name=start:stop:step` (stop included) or `name=v1,v2,...`, and their product.

use crate::case::{parse_value, split_assignment, Case};
use crate::error::CliError;

/// Most points one axis may have.
const MAX_AXIS_POINTS: usize = 1_000_000;

/// One swept parameter and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The FMU name of the parameter or input.
    pub name: String,
    /// The values, in order.
    pub values: Vec<f64>,
}

impl Axis {
    /// Parses `name=start:stop:step` or `name=v1,v2,...` and checks every value against `base`.
    pub fn parse(text: &str, base: &Case) -> Result<Self, CliError> {
        let (name, spec) = split_assignment(text)?;
        let values = if spec.contains(':') {
            range_values(name, spec)?
        } else {
            spec.split(',')
                .map(|v| parse_value(name, v.trim()))
                .collect::<Result<Vec<_>, _>>()?
        };
        // Every value must be settable; report the first that is not.
        for &v in &values {
            base.clone().set(name, v)?;
        }
        Ok(Axis {
            name: name.to_string(),
            values,
        })
    }
}

fn range_values(name: &str, spec: &str) -> Result<Vec<f64>, CliError> {
    let parts: Vec<&str> = spec.split(':').collect();
    let bad = || {
        CliError::Usage(format!(
            "{name}={spec} is not a range: expected start:stop:step with step > 0 and stop >= start"
        ))
    };
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut numbers = [0.0; 3];
    for (slot, part) in numbers.iter_mut().zip(&parts) {
        *slot = parse_value(name, part.trim())?;
    }
    let [start, stop, step] = numbers;
    if !start.is_finite() || !stop.is_finite() || !step.is_finite() || step <= 0.0 || stop < start {
        return Err(bad());
    }
    // Count the points with a tolerance so that 100:280:1 has 181 and 0:5:0.1 has 51.
    let intervals = ((stop - start) / step * (1.0 + 1e-12) + 1e-9).floor();
    if intervals >= MAX_AXIS_POINTS as f64 {
        return Err(CliError::Usage(format!(
            "{name}={spec} has more than {MAX_AXIS_POINTS} points"
        )));
    }
    Ok((0..=intervals as usize)
        .map(|i| start + i as f64 * step)
        .collect())
}

/// The Cartesian product of the axes, first axis slowest: one value per axis for each point.
pub fn product(axes: &[Axis]) -> Vec<Vec<f64>> {
    let mut points: Vec<Vec<f64>> = vec![Vec::new()];
    for axis in axes {
        points = points
            .into_iter()
            .flat_map(|prefix| {
                axis.values.iter().map(move |&v| {
                    let mut p = prefix.clone();
                    p.push(v);
                    p
                })
            })
            .collect();
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;
    use tether_model::Preset;

    fn base() -> Case {
        let (params, op) = Preset::PaperBase.build();
        Case::new(params, op)
    }

    #[test]
    fn ranges_include_the_stop() {
        let a = Axis::parse("cable_length=100:280:1", &base()).unwrap();
        assert_eq!(a.values.len(), 181);
        assert_eq!(a.values[0], 100.0);
        assert_eq!(a.values[180], 280.0);
        let a = Axis::parse("gust_period=0.1:5:0.1", &base()).unwrap();
        assert_eq!(a.values.len(), 50);
        assert!((a.values[49] - 5.0).abs() < 1e-12);
        let a = Axis::parse("gust_amplitude=0:20:0.5", &base()).unwrap();
        assert_eq!(a.values.len(), 41);
    }

    #[test]
    fn lists_and_selector_item_names() {
        let a = Axis::parse("tether_model=lumped,galerkin", &base()).unwrap();
        assert_eq!(a.values, vec![1.0, 2.0]);
        let a = Axis::parse("wind_speed=3, 5", &base()).unwrap();
        assert_eq!(a.values, vec![3.0, 5.0]);
    }

    #[test]
    fn bad_grids_are_usage_errors() {
        for text in [
            "cable_length=100:280",
            "cable_length=100:280:0",
            "cable_length=280:100:1",
            "cable_length=-10:10:5",
            "no_such=1:2:1",
            "cable_length",
        ] {
            let e = Axis::parse(text, &base()).unwrap_err();
            assert_eq!(e.exit_code(), 2, "{text}");
        }
        let m = Axis::parse("cable_length=-10:10:5", &base())
            .unwrap_err()
            .to_string();
        assert!(m.contains("cable_length = -10") && m.contains("> 0"), "{m}");
    }

    #[test]
    fn product_is_first_axis_slowest() {
        let axes = vec![
            Axis {
                name: "a".into(),
                values: vec![1.0, 2.0],
            },
            Axis {
                name: "b".into(),
                values: vec![10.0, 20.0, 30.0],
            },
        ];
        let p = product(&axes);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![1.0, 10.0]);
        assert_eq!(p[2], vec![1.0, 30.0]);
        assert_eq!(p[3], vec![2.0, 10.0]);
    }
}
