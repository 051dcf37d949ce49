//! The `fmuResourceLocation` argument of `fmi2Instantiate`: a `file:` URI, percent-encoded.

use std::path::PathBuf;

/// The local path of a `file:` URI (`file:///p`, `file://localhost/p` or `file:/p`), with
/// percent-escapes decoded. Anything else is refused with the reason.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI"))?;
    let path = if let Some(after_authority) = rest.strip_prefix("//") {
        let slash = after_authority.find('/').unwrap_or(after_authority.len());
        let (host, path) = after_authority.split_at(slash);
        if !host.is_empty() && host != "localhost" {
            return Err(format!("\"{uri}\" names the remote host \"{host}\""));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("\"{uri}\" does not hold an absolute path"));
    }
    percent_decode(path).map(PathBuf::from)
}

fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .filter(|&b| b != 0)
                .ok_or_else(|| format!("bad percent-escape in \"{text}\""))?;
            decoded.push(hex);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(decoded).map_err(|_| format!("\"{text}\" does not decode to UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_three_spellings_of_a_local_file_uri() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "file:/tmp/fmu/resources",
        ] {
            assert_eq!(
                file_uri_to_path(uri),
                Ok(PathBuf::from("/tmp/fmu/resources")),
                "{uri}"
            );
        }
    }

    #[test]
    fn decodes_percent_escapes() {
        assert_eq!(
            file_uri_to_path("file:///tmp/my%20fmu/r%C3%A9s"),
            Ok(PathBuf::from("/tmp/my fmu/rés"))
        );
    }

    #[test]
    fn refuses_other_schemes_hosts_and_bad_escapes() {
        assert!(file_uri_to_path("http://example.org/x").is_err());
        assert!(file_uri_to_path("file://server/share").is_err());
        assert!(file_uri_to_path("file:///tmp/%zz").is_err());
        assert!(file_uri_to_path("file:///tmp/%+1").is_err());
        assert!(file_uri_to_path("file:///tmp/a%00b").is_err());
        assert!(file_uri_to_path("file:relative/path").is_err());
    }
}
