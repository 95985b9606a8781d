//! What the window says it did: the latest note (saved, loaded, wrote a
//! screenshot) and the latest error, which stays, in red, until dismissed.
//! Kept apart from the frame-time line, so a message is never overwritten
//! by the next frame.

/// The window's messages.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Messages {
    note: Option<String>,
    error: Option<String>,
    /// Everything said, oldest first (the last hundred): the tooltip's history.
    history: Vec<(Level, String)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Note,
    Error,
}

const HISTORY: usize = 100;

impl Messages {
    /// Something done: shown until the next note.
    pub fn note(&mut self, text: impl Into<String>) {
        let text = text.into();
        self.remember(Level::Note, &text);
        self.note = Some(text);
    }

    /// Something that failed: shown in red until dismissed or replaced.
    pub fn error(&mut self, text: impl Into<String>) {
        let text = text.into();
        self.remember(Level::Error, &text);
        self.error = Some(text);
    }

    fn remember(&mut self, level: Level, text: &str) {
        if self.history.len() == HISTORY {
            self.history.remove(0);
        }
        self.history.push((level, text.to_string()));
    }

    pub fn dismiss_error(&mut self) {
        self.error = None;
    }

    pub fn latest_note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    pub fn latest_error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    pub fn history(&self) -> &[(Level, String)] {
        &self.history
    }
}

/// An error and its causes, as one line: "cannot write a.png: No space left".
pub fn error_chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}
