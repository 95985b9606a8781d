//! Numbers as people read them, in messages and headings: at most six
//! significant digits, no rounding noise (`4`, not `4.000000000000003`),
//! an exponent for the very large and the very small (`1e300`, `2.5e-9`).
//! Files keep full precision; this is for text meant to be read.

/// `x` to at most six significant digits, in the shortest form that shows
/// them: plain between 1e-4 and 1e6, else with an exponent. `-0` is `0`;
/// NaN and the infinities are spelled out.
pub fn number(x: f64) -> String {
    number_to(x, 6)
}

/// `x` to at most `digits` significant digits (1 to 17), as [`number`].
pub fn number_to(x: f64, digits: usize) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = digits.clamp(1, 17);
    // Round to `digits` significant digits through the exponent form, then
    // print the shortest text that reads back as the rounded value.
    let rounded: f64 = format!("{:.*e}", digits - 1, x).parse().unwrap_or(x);
    let exponent = rounded.abs().log10().floor();
    if (-4.0..6.0).contains(&exponent) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// `a` and `b` to six significant digits, or as many more as it takes
/// for the two texts to differ where the numbers do (a bound and a value
/// just over it: `4.0000001` against `4`, not `4` against `4`).
pub fn apart(a: f64, b: f64) -> (String, String) {
    let mut digits = 6;
    loop {
        let (x, y) = (number_to(a, digits), number_to(b, digits));
        if x != y || a == b || digits >= 17 {
            return (x, y);
        }
        digits += 1;
    }
}

/// `x` for a file: the shortest text that reads back as exactly `x`, plain
/// between 1e-4 and 1e6 and with an exponent outside (`5.62225337335275e-23`,
/// not 23 zeros); an exact zero (either sign) as `0`; empty where there is
/// no number (NaN, the infinities): an undefined cell of a CSV file.
pub fn exact(x: f64) -> String {
    let mut text = String::new();
    write_exact(&mut text, x);
    text
}

/// [`exact`] added to `out`, with no allocation of its own (a study's
/// millions of cells).
pub fn write_exact(out: &mut String, x: f64) {
    use std::fmt::Write;
    if !x.is_finite() {
        return;
    }
    if x == 0.0 {
        out.push('0');
        return;
    }
    // Writing into a String cannot fail.
    let _ = if (1e-4..1e6).contains(&x.abs()) {
        write!(out, "{x}")
    } else {
        write!(out, "{x:e}")
    };
}

/// A unit for deflections of this size: µm for a barrel's, mm for a
/// bridge's (from 1 mm up), and its scale from metres.
pub fn deflection_unit(largest_m: f64) -> (&'static str, f64) {
    if largest_m.abs() >= 1e-3 {
        ("mm", 1e3)
    } else {
        ("µm", 1e6)
    }
}

/// A whole number with its thousands set apart by thin spaces: 15000 →
/// "15 000" (how a factor such as an exaggeration reads on screen).
pub fn grouped(x: f64) -> String {
    let digits = format!("{:.0}", x.round());
    let (sign, digits) = match digits.strip_prefix('-') {
        Some(rest) => ("-", rest.to_string()),
        None => ("", digits),
    };
    let mut out = sign.to_string();
    for (i, ch) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push('\u{2009}');
        }
        out.push(ch);
    }
    out
}

/// A size in bytes as people read it: "812 MB", "13 GB".
pub fn bytes(n: f64) -> String {
    let units = [("GB", 1e9), ("MB", 1e6), ("kB", 1e3)];
    for (unit, size) in units {
        if n >= size {
            return format!("{} {unit}", number_to(n / size, 3));
        }
    }
    format!("{} bytes", number_to(n, 3))
}

#[cfg(test)]
mod tests {
    use super::{exact, grouped, number};

    #[test]
    fn file_numbers_read_back_exactly() {
        for (x, text) in [
            (5.62225337335275e-23, "5.62225337335275e-23"),
            (0.0, "0"),
            (-0.0, "0"),
            (0.8, "0.8"),
            (0.03333333333333333, "0.03333333333333333"),
            (2.1e11, "2.1e11"),
            (-1.5e-7, "-1.5e-7"),
            (f64::NAN, ""),
            (f64::INFINITY, ""),
        ] {
            assert_eq!(exact(x), text, "{x:e}");
        }
        // Whatever the value, the text reads back as it, bit for bit.
        let mut x = 1.234567890123e-300_f64;
        while x < 1e300 {
            assert_eq!(exact(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
            assert_eq!(exact(-x).parse::<f64>().unwrap().to_bits(), (-x).to_bits());
            x *= 7.77;
        }
    }

    #[test]
    fn thousands_are_set_apart() {
        assert_eq!(grouped(15000.0), "15\u{2009}000");
        assert_eq!(grouped(500.0), "500");
        assert_eq!(grouped(1234567.4), "1\u{2009}234\u{2009}567");
        assert_eq!(grouped(-20000.0), "-20\u{2009}000");
    }

    #[test]
    fn numbers_read_as_written() {
        for (x, text) in [
            (4.000000000000003, "4"),
            (0.30000000000000004, "0.3"),
            (0.00009999999999999999, "0.0001"),
            (1e300, "1e300"),
            (-2.5e-9, "-2.5e-9"),
            (141149.94011335404, "141150"),
            (2.1e11, "2.1e11"),
            (-0.0, "0"),
            (123456.7, "123457"),
            (999999.7, "1e6"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(number(x), text, "{x:e}");
        }
    }
}
