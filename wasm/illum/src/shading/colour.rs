//! Colours of the scene description: a reflection coefficient or an intensity, written as one
//! number (grey: the same value in every channel) or as an `[r, g, b]` triple.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Red, green and blue, in f64 as the scene description holds them. A grey value serializes
/// back to one number, so a link or a scene file keeps the form it was written in.
#[derive(Debug, Clone, Copy, PartialEq, Default, ts_rs::TS)]
#[ts(type = "number | [number, number, number]")]
pub struct Rgb(pub [f64; 3]);

impl Rgb {
    pub const fn grey(v: f64) -> Rgb {
        Rgb([v, v, v])
    }

    pub fn is_grey(self) -> bool {
        self.0[0] == self.0[1] && self.0[1] == self.0[2]
    }

    /// The largest channel (a coefficient is "zero" when every channel is).
    pub fn max(self) -> f64 {
        self.0[0].max(self.0[1]).max(self.0[2])
    }

    pub fn scale(self, k: f64) -> Rgb {
        Rgb(self.0.map(|c| c * k))
    }
}

/// One number for a colour, for plots and profiles: the value itself when the channels are
/// equal (so a grey image keeps its exact intensities), the Rec. 709 luminance
/// `0.2126·R + 0.7152·G + 0.0722·B` otherwise.
pub fn luminance(rgb: [f64; 3]) -> f64 {
    if rgb[0] == rgb[1] && rgb[1] == rgb[2] {
        rgb[0]
    } else {
        0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
    }
}

impl From<f64> for Rgb {
    fn from(v: f64) -> Rgb {
        Rgb::grey(v)
    }
}

impl Serialize for Rgb {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if self.is_grey() {
            s.serialize_f64(self.0[0])
        } else {
            self.0.serialize(s)
        }
    }
}

impl<'de> Deserialize<'de> for Rgb {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Rgb, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Form {
            Grey(f64),
            Triple([f64; 3]),
        }
        match Form::deserialize(d) {
            Ok(Form::Grey(v)) => Ok(Rgb::grey(v)),
            Ok(Form::Triple(t)) => Ok(Rgb(t)),
            Err(_) => Err(serde::de::Error::custom(
                "expected a number or a list [r, g, b]",
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grey_and_triples_round_trip_in_their_own_form() {
        let g: Rgb = serde_json::from_str("0.25").unwrap();
        assert_eq!(g, Rgb::grey(0.25));
        assert_eq!(serde_json::to_string(&g).unwrap(), "0.25");
        let c: Rgb = serde_json::from_str("[1, 0.5, 0]").unwrap();
        assert_eq!(c.0, [1.0, 0.5, 0.0]);
        assert_eq!(serde_json::to_string(&c).unwrap(), "[1.0,0.5,0.0]");
        assert!(serde_json::from_str::<Rgb>("[1, 2]").is_err());
        assert!(serde_json::from_str::<Rgb>("\"red\"").is_err());
        assert_eq!(c.max(), 1.0);
        assert_eq!(luminance([0.3; 3]), 0.3);
        assert!((luminance([1.0, 0.0, 0.0]) - 0.2126).abs() < 1e-15);
    }
}
