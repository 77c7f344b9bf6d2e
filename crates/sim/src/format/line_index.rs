//! Byte offset → (line, column in characters), in logarithmic time after one linear pass.
//!
//! roxmltree's own `text_pos_at` scans from the start of the input on every call, so
//! locating every element of a large file was quadratic (40 000 elements: seconds). The index
//! keeps the byte offset of every line start and the character count before every
//! [`BLOCK`]-byte block, so a lookup is a binary search plus a scan of at most one block.

/// Bytes per character-count checkpoint.
const BLOCK: usize = 256;

/// Positions in one text (built once, queried many times).
#[derive(Debug, Clone)]
pub(crate) struct LineIndex<'a> {
    text: &'a str,
    /// Byte offset of the first character of every line (the first is 0).
    line_starts: Vec<usize>,
    /// Characters before byte `k · BLOCK`, for every block start.
    block_chars: Vec<usize>,
}

/// A UTF-8 byte that starts a character (not a continuation byte `10xxxxxx`).
fn starts_char(b: u8) -> bool {
    b & 0xC0 != 0x80
}

impl<'a> LineIndex<'a> {
    /// Indexes `text` (one pass).
    pub fn new(text: &'a str) -> Self {
        let bytes = text.as_bytes();
        let mut line_starts = vec![0];
        line_starts.extend(
            bytes
                .iter()
                .enumerate()
                .filter(|(_, &b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        let mut block_chars = Vec::with_capacity(bytes.len() / BLOCK + 1);
        let mut chars = 0;
        for block in bytes.chunks(BLOCK) {
            block_chars.push(chars);
            chars += block.iter().filter(|&&b| starts_char(b)).count();
        }
        block_chars.push(chars);
        Self {
            text,
            line_starts,
            block_chars,
        }
    }

    /// Characters before byte `offset` (clamped to the text).
    fn chars_before(&self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        let block = offset / BLOCK;
        let start = block * BLOCK;
        let base = self.block_chars.get(block).copied().unwrap_or(0);
        let bytes = self.text.as_bytes().get(start..offset).unwrap_or(&[]);
        base + bytes.iter().filter(|&&b| starts_char(b)).count()
    }

    /// 1-based (line, column in characters) of byte `offset` (clamped to the text's end).
    pub fn position(&self, offset: usize) -> (u32, u32) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= offset).max(1);
        let start = self.line_starts[line - 1];
        let column = if offset - start <= BLOCK {
            // Short distance (most lines): count the characters in between directly.
            let between = self.text.as_bytes().get(start..offset).unwrap_or(&[]);
            between.iter().filter(|&&b| starts_char(b)).count() + 1
        } else {
            self.chars_before(offset) - self.chars_before(start) + 1
        };
        (clamp_u32(line), clamp_u32(column))
    }

    /// The position just after the last character (where a truncated file ends).
    pub fn end(&self) -> (u32, u32) {
        self.position(self.text.len())
    }
}

pub(crate) fn clamp_u32(v: usize) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The slow reference: count from the start.
    fn naive(text: &str, offset: usize) -> (u32, u32) {
        let prefix = &text[..offset];
        let line = prefix.matches('\n').count() + 1;
        let col = prefix.rsplit('\n').next().unwrap_or("").chars().count() + 1;
        (clamp_u32(line), clamp_u32(col))
    }

    #[test]
    fn agrees_with_counting_from_the_start() {
        let mut text = String::new();
        for i in 0..400 {
            text.push_str(&"é·x".repeat(i % 7));
            text.push_str(if i % 5 == 0 { "\r\n" } else { "\n" });
            text.push_str(&"a".repeat(i));
        }
        let index = LineIndex::new(&text);
        for (offset, _) in text.char_indices().step_by(13) {
            assert_eq!(index.position(offset), naive(&text, offset), "at {offset}");
        }
        assert_eq!(index.end(), naive(&text, text.len()));
        assert_eq!(LineIndex::new("").position(5), (1, 1));
    }
}
