//! Crafted PNG files for the image-limit tests of the core and the CLI (a module of the core's
//! test suite, included by the CLI's with `#[path]`): a header that claims any size, with
//! correct checksums, and no pixels behind it.

/// CRC-32 (IEEE 802.3, as PNG chunks use it), bit by bit — independent of any PNG library.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// One PNG chunk: length, type, data, CRC over type and data.
pub fn chunk(kind: &[u8; 4], data: &[u8]) -> Vec<u8> {
    let mut out = (data.len() as u32).to_be_bytes().to_vec();
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    out.extend_from_slice(&body);
    out.extend_from_slice(&crc32(&body).to_be_bytes());
    out
}

/// A PNG signature and a valid IHDR chunk claiming `w × h` 8-bit RGBA pixels, then a tiny IDAT
/// and IEND: the header is well-formed, the pixel data does not exist.
pub fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    let mut f = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = w.to_be_bytes().to_vec();
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]); // depth 8, RGBA, deflate, no filter, no interlace
    f.extend(chunk(b"IHDR", &ihdr));
    f.extend(chunk(
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    ));
    f.extend(chunk(b"IEND", &[]));
    f
}

#[test]
fn the_crc_of_every_png_end_chunk() {
    // Every PNG file ends in 00 00 00 00 49 45 4E 44 AE 42 60 82: IEND's CRC is AE426082.
    assert_eq!(chunk(b"IEND", &[]), b"\0\0\0\0IEND\xAE\x42\x60\x82");
}
