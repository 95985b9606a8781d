//! Standard output that cannot panic: a closed pipe (`stepbeam modes | head
//! -1`) or a full disk (`> /dev/full`) is an error kept for the end, not a
//! panic in `println!`. After the first failed write the rest is skipped.

use std::fmt;
use std::io::{self, Write};

/// Where a command prints its results.
pub struct Out<'a> {
    writer: &'a mut dyn Write,
    error: Option<io::Error>,
}

impl<'a> Out<'a> {
    pub fn new(writer: &'a mut dyn Write) -> Out<'a> {
        Out {
            writer,
            error: None,
        }
    }

    /// One line (the newline added).
    pub fn line(&mut self, args: fmt::Arguments<'_>) {
        self.part(args);
        self.part(format_args!("\n"));
    }

    /// Text without a newline.
    pub fn part(&mut self, args: fmt::Arguments<'_>) {
        if self.error.is_none()
            && let Err(e) = self.writer.write_fmt(args)
        {
            self.error = Some(e);
        }
    }

    /// Flushes; the first error met, if any.
    pub fn finish(mut self) -> io::Result<()> {
        if self.error.is_none()
            && let Err(e) = self.writer.flush()
        {
            self.error = Some(e);
        }
        self.error.map_or(Ok(()), Err)
    }
}

impl Write for Out<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if let Some(e) = &self.error {
            return Err(io::Error::new(e.kind(), e.to_string()));
        }
        self.writer.write(buf).inspect_err(|e| {
            self.error = Some(io::Error::new(e.kind(), e.to_string()));
        })
    }

    fn flush(&mut self) -> io::Result<()> {
        self.writer.flush()
    }
}

/// `say!(out, "…", args)`: a line to a command's output.
macro_rules! say {
    ($out:expr) => {
        $out.line(format_args!(""))
    };
    ($out:expr, $($arg:tt)*) => {
        $out.line(format_args!($($arg)*))
    };
}

/// `say_part!(out, "…", args)`: text without a newline.
macro_rules! say_part {
    ($out:expr, $($arg:tt)*) => {
        $out.part(format_args!($($arg)*))
    };
}

pub(crate) use {say, say_part};
