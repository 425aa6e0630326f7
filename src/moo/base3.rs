//! Genes of three values packed base 3: five genes per byte (3^5 = 243 <= 256), the first
//! gene the lowest digit, then standard base64 with padding. The compact form of the
//! deception problem's chromosomes in files and checkpoints.

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Marks a byte that is not a base64 digit in [`B64_VALUE`].
const NOT_B64: u8 = 0xff;

/// Each byte's base64 value (its index in [`B64`]), or [`NOT_B64`]: one load per
/// character instead of a search of the alphabet (which was most of a front's load time).
const B64_VALUE: [u8; 256] = {
    let mut t = [NOT_B64; 256];
    let mut i = 0;
    while i < 64 {
        t[B64[i] as usize] = i as u8;
        i += 1;
    }
    t
};

/// `genes`, each taken as its offset from `min` clamped to `0..=2`, packed and encoded.
pub fn encode(genes: &[u8], min: u8) -> String {
    let bytes: Vec<u8> = genes
        .chunks(5)
        .map(|c| {
            c.iter()
                .rev()
                .fold(0u8, |acc, &g| acc * 3 + g.saturating_sub(min).min(2))
        })
        .collect();
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(B64[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The inverse of [`encode`] for `len` genes: each in `min..=min + 2`.
pub fn decode(s: &str, len: usize, min: u8) -> Result<Vec<u8>, String> {
    let need = len.div_ceil(5);
    let width = need.div_ceil(3) * 4;
    if s.len() > width {
        return Err(format!(
            "packed genes are {} characters long, expected {width} ({len} genes)",
            s.len()
        ));
    }
    let mut bytes = Vec::with_capacity(s.len() * 3 / 4);
    let mut acc = 0u32;
    let mut bits = 0;
    for ch in s.bytes() {
        if ch == b'=' {
            break;
        }
        let v = B64_VALUE[ch as usize];
        if v == NOT_B64 {
            return Err(format!("packed genes contain {:?}, not base64", ch as char));
        }
        acc = acc << 6 | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            bytes.push((acc >> bits & 0xff) as u8);
        }
    }
    if bytes.len() != need {
        return Err(format!(
            "packed genes hold {} bytes, expected {need} ({len} genes)",
            bytes.len()
        ));
    }
    if min > u8::MAX - 2 {
        return Err(format!(
            "packed genes: the lowest gene {min} leaves no room for three values"
        ));
    }
    let mut genes = Vec::with_capacity(len);
    for (i, &b) in bytes.iter().enumerate() {
        if b >= 243 {
            return Err(format!("packed byte {i} is {b}, must be < 243"));
        }
        let mut v = b;
        for _ in 0..5 {
            if genes.len() < len {
                genes.push(min + v % 3);
            }
            v /= 3;
        }
    }
    Ok(genes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_at_every_length() {
        for len in 0..40usize {
            let genes: Vec<u8> = (0..len).map(|i| 7 + (i * 7 % 3) as u8).collect();
            let s = encode(&genes, 7);
            assert_eq!(s.len(), len.div_ceil(5).div_ceil(3) * 4);
            assert_eq!(decode(&s, len, 7), Ok(genes));
        }
        assert!(decode("AAA=", 2, 254).is_err());
    }
}
