//! What a benchmark report says about where and when it ran: host name, CPU model, core
//! count (Linux `/proc` where available, "unknown" elsewhere) and the current UTC time
//! (formatted by the `time` crate).

use time::OffsetDateTime;
use time::format_description::BorrowedFormatItem;

/// The host name, or "unknown".
#[must_use]
pub fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|s| s.trim().to_owned())
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".to_owned())
}

/// The CPU model name, or "unknown".
#[must_use]
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".to_owned())
}

/// Logical cores available to this process.
#[must_use]
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
}

/// One line describing the machine: host, CPU, cores.
#[must_use]
pub fn describe() -> String {
    format!("{} ({}, {} cores)", hostname(), cpu_model(), cores())
}

/// The format of [`utc_string`] and [`now_utc`], in `time`'s format description syntax.
const UTC_FORMAT: &str = "[year]-[month]-[day] [hour]:[minute]:[second] UTC";

/// `t` as `YYYY-MM-DD HH:MM:SS UTC` (`None` only if formatting fails, which a valid time
/// and the constant format rule out).
fn format_utc(t: OffsetDateTime) -> Option<String> {
    let items: Vec<BorrowedFormatItem<'_>> = time::format_description::parse(UTC_FORMAT).ok()?;
    t.to_offset(time::UtcOffset::UTC).format(&items).ok()
}

/// `secs` since the Unix epoch as `YYYY-MM-DD HH:MM:SS UTC`; past the year 9999 (which
/// the format cannot hold) as `<secs> s after the Unix epoch`.
#[must_use]
pub fn utc_string(secs: u64) -> String {
    i64::try_from(secs)
        .ok()
        .and_then(|s| OffsetDateTime::from_unix_timestamp(s).ok())
        .and_then(format_utc)
        .unwrap_or_else(|| format!("{secs} s after the Unix epoch"))
}

/// The current time as [`utc_string`] (whole seconds, rounded down).
#[must_use]
pub fn now_utc() -> String {
    let now = OffsetDateTime::now_utc();
    format_utc(now).unwrap_or_else(|| format!("{} s after the Unix epoch", now.unix_timestamp()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_keep_their_reference_values() {
        for (secs, want) in [
            (0, "1970-01-01 00:00:00 UTC"),
            (951_782_400, "2000-02-29 00:00:00 UTC"),
            (1_700_000_000, "2023-11-14 22:13:20 UTC"),
            (253_402_300_799, "9999-12-31 23:59:59 UTC"),
            (253_402_300_800, "253402300800 s after the Unix epoch"),
        ] {
            assert_eq!(utc_string(secs), want);
        }
        let now = now_utc();
        assert!(now.len() == 23 && now.ends_with(" UTC") && now > utc_string(1_700_000_000));
        assert!(!describe().is_empty());
    }
}
