"""Scoring a prompt's candidate continuations with llama.cpp in one batched decode.

SayCan-style choice needs the log-probability of each candidate action's whole text after
the prompt. :class:`ContinuationScorer` keeps its own llama.cpp context over the loaded model,
with one KV-cache sequence per candidate: the prompt is evaluated once (its longest prefix
shared with the previous prompt is reused), its cache cells are shared by every candidate
sequence (``kv_unified``: a copy only tags cells), and all candidates' tokens go through
the model together in one batch -- one matrix-matrix pass instead of one small decode per
candidate -- as a token trie: a prefix several candidates share (`` [walk] <``) is one batch
token that belongs to all their sequences, so its logits are computed once.

Contents: :class:`ContinuationScorer`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["ContinuationScorer"]


class ContinuationScorer:
    """Token log-probabilities of candidate continuations of a prompt.

    :param llm: a loaded ``llama_cpp.Llama`` (its model is shared; its own context is not
        touched).
    :param n_ctx: context size of the scoring context (prompt + the longest candidate).
    :param n_threads: CPU threads.
    :param max_sequences: candidates scored in one batch (more are done in several).
    :param n_batch: tokens per decode call.
    """

    def __init__(
        self,
        llm: Any,
        n_ctx: int,
        n_threads: int,
        max_sequences: int = 32,
        n_batch: int = 512,
    ) -> None:
        import llama_cpp
        from llama_cpp import _internals

        self._lib = llama_cpp
        params = llama_cpp.llama_context_default_params()
        params.n_ctx = int(n_ctx)
        params.n_batch = int(n_batch)
        params.n_ubatch = int(n_batch)
        params.n_seq_max = int(max_sequences) + 1
        params.kv_unified = True
        params.n_threads = int(n_threads)
        params.n_threads_batch = int(n_threads)
        self._ctx = _internals.LlamaContext(model=llm._model, params=params, verbose=False)
        self._batch = _internals.LlamaBatch(
            n_tokens=int(n_batch), embd=0, n_seq_max=int(max_sequences) + 1, verbose=False
        )
        self._n_vocab = int(llm.n_vocab())
        self.n_ctx = int(n_ctx)
        self.n_batch = int(n_batch)
        self.max_sequences = int(max_sequences)
        self._cached: list[int] = []
        self.decodes = 0

    def close(self) -> None:
        """Free the scoring context and its batch (the model stays loaded)."""
        self._batch.close()
        self._ctx.close()

    # ------------------------------------------------------------------ batch filling
    def _fill(self, items: Sequence[tuple[int, int, int | Sequence[int], bool]]) -> None:
        """Put ``(token, position, sequence(s), wants_logits)`` items in the batch."""
        b = self._batch.batch
        b.n_tokens = len(items)
        for i, (token, pos, seq, logits) in enumerate(items):
            seqs = (seq,) if isinstance(seq, int) else tuple(seq)
            b.token[i] = token
            b.pos[i] = pos
            b.n_seq_id[i] = len(seqs)
            for j, sid in enumerate(seqs):
                b.seq_id[i][j] = sid
            b.logits[i] = logits

    def _decode(self) -> None:
        self._ctx.decode(self._batch)
        self.decodes += 1

    def _row(self, i: int) -> np.ndarray:
        ptr = self._lib.llama_get_logits_ith(self._ctx.ctx, i)
        return np.ctypeslib.as_array(ptr, shape=(self._n_vocab,))

    def _forget(self, seq: int, p0: int) -> None:
        self._lib.llama_memory_seq_rm(self._ctx.memory, seq, p0, -1)

    # ------------------------------------------------------------------ scoring
    def _eval_prompt(self, ptoks: Sequence[int]) -> np.ndarray:
        """Evaluate the prompt in sequence 0; the log-softmax after its last token."""
        k = 0
        for a, b in zip(self._cached, ptoks, strict=False):
            if a != b:
                break
            k += 1
        k = min(k, len(ptoks) - 1)  # re-evaluate at least the last token: we need its logits
        self._forget(-1, k)
        self._cached = list(ptoks[:k])
        last = None
        for start in range(k, len(ptoks), self.n_batch):
            chunk = ptoks[start : start + self.n_batch]
            end = start + len(chunk)
            last_pos = len(ptoks) - 1
            self._fill([(t, start + i, 0, start + i == last_pos) for i, t in enumerate(chunk)])
            self._decode()
            self._cached.extend(chunk)
            if end == len(ptoks):
                last = len(chunk) - 1
        assert last is not None
        return _log_softmax(self._row(last).astype(np.float64))

    def score(self, ptoks: Sequence[int], continuations: Sequence[Sequence[int]]) -> np.ndarray:
        """Total log-probability of each continuation after the prompt tokens ``ptoks``.

        :raises ValueError: an empty continuation, or the prompt plus a continuation does
            not fit ``n_ctx``.
        :raises RuntimeError: llama.cpp failed to decode.
        """
        if not ptoks:
            raise ValueError("score needs a non-empty prompt")
        if any(len(c) == 0 for c in continuations):
            raise ValueError("every continuation needs at least one token")
        longest = max((len(c) for c in continuations), default=0)
        if len(ptoks) + longest > self.n_ctx:
            raise ValueError(
                f"prompt of {len(ptoks)} tokens + a {longest}-token continuation does not fit "
                f"n_ctx={self.n_ctx}"
            )
        first = self._eval_prompt(ptoks)
        n_past = len(ptoks)
        totals = np.array([float(first[c[0]]) for c in continuations])
        pending = [(k, list(c)) for k, c in enumerate(continuations) if len(c) > 1]
        while pending:
            group: list[tuple[int, list[int]]] = []
            used = 0
            while pending and len(group) < self.max_sequences:
                k, c = pending[0]
                if group and used + len(c) - 1 > self.n_batch:
                    break
                group.append(pending.pop(0))
                used += len(c) - 1
            # one batch item per distinct prefix (a token trie): a prefix that several
            # candidates share is one token in all their sequences, evaluated once
            node_row: dict[tuple[int, ...], int] = {}
            node_seqs: dict[tuple[int, ...], list[int]] = {}
            for s, (_k, c) in enumerate(group, start=1):
                self._lib.llama_memory_seq_cp(self._ctx.memory, 0, s, 0, n_past)
                for j in range(len(c) - 1):
                    node_seqs.setdefault(tuple(c[: j + 1]), []).append(s)
            items = []
            for prefix, seqs_of in node_seqs.items():
                node_row[prefix] = len(items)
                items.append((prefix[-1], n_past + len(prefix) - 1, seqs_of, True))
            self._fill(items)
            self._decode()
            lse: dict[int, float] = {}
            for k, c in group:
                for j in range(len(c) - 1):
                    row = node_row[tuple(c[: j + 1])]
                    logits = self._row(row)
                    if row not in lse:
                        peak = float(logits.max())
                        lse[row] = peak + float(np.log(np.exp(logits - peak).sum()))
                    totals[k] += float(logits[c[j + 1]]) - lse[row]
            for s in range(1, len(group) + 1):
                self._forget(s, -1)
        return totals


def _log_softmax(logits: np.ndarray) -> np.ndarray:
    return logits - np.logaddexp.reduce(logits)
