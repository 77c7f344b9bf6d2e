// The code editor of the agent panel: CodeMirror 6 (npm `codemirror`) with JavaScript or
// Python highlighting and lint-style error markers. Loaded as its own chunk when the panel
// opens first, so the main bundle does not carry it.
import { EditorView, basicSetup } from "codemirror";
import { Compartment, EditorState } from "@codemirror/state";
import { javascript } from "@codemirror/lang-javascript";
import { python } from "@codemirror/lang-python";
import { lintGutter, setDiagnostics } from "@codemirror/lint";
import type { Language } from "../user/api";

export interface CodeEditor {
  code(): string;
  setCode(code: string, language: Language): void;
  /** Marks `line` (1-based; the column when known) with `message`. */
  mark(line: number, column: number | null, message: string): void;
  clearMarks(): void;
  focus(): void;
}

export function createEditor(parent: HTMLElement, code: string, language: Language, onChange: (code: string) => void): CodeEditor {
  const lang = new Compartment();
  const mode = (l: Language) => (l === "python" ? python() : javascript());
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: code,
      extensions: [
        basicSetup,
        lang.of(mode(language)),
        lintGutter(),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) {
            view.dispatch(setDiagnostics(u.state, []));
            onChange(u.state.doc.toString());
          }
        }),
        EditorView.theme({ "&": { height: "100%", fontSize: "13px" }, ".cm-scroller": { fontFamily: "ui-monospace, monospace" } }),
      ],
    }),
  });
  return {
    code: () => view.state.doc.toString(),
    setCode(next, l) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: next }, effects: lang.reconfigure(mode(l)) });
    },
    mark(line, column, message) {
      const doc = view.state.doc;
      const l = doc.line(Math.max(1, Math.min(doc.lines, line)));
      const from = column !== null ? Math.min(l.to, l.from + Math.max(0, column - 1)) : l.from;
      const to = Math.max(from + 1, column !== null ? Math.min(l.to, from + 1) : l.to);
      view.dispatch(setDiagnostics(view.state, [{ from, to: Math.min(to, doc.length), severity: "error", message }]));
      view.dispatch({ selection: { anchor: from }, scrollIntoView: true });
    },
    clearMarks() {
      view.dispatch(setDiagnostics(view.state, []));
    },
    focus: () => view.focus(),
  };
}
