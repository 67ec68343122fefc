"""A LangChain vector store over a FAISS inner-product index, without langchain-community.

langchain-community's ``FAISS`` store brought 14 packages (66.7 MB: SQLAlchemy, aiohttp,
langchain-classic, ...) into every install for what is a lookup of row ids in a flat index; the
one small package on PyPI that offers the same (``langchain-faiss-vectorstore`` 0.1.0, one
release) defaults to L2 over an ``IndexIDMap`` and has no search by vector. This is the part we
use: LangChain's own ``VectorStore`` interface, FAISS doing the search, scores as cosines
(vectors are normalised, inner product = cosine), documents kept in memory in index order.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from langchain_core.documents import Document
from langchain_core.embeddings import Embeddings
from langchain_core.vectorstores import VectorStore


class FaissStore(VectorStore):
    """Read-only: the index is built (and cached) by :mod:`flexsim.translate.retrieval`."""

    def __init__(self, embeddings: Embeddings, index: Any, docs: Sequence[Document]) -> None:
        if index.ntotal != len(docs):
            raise ValueError(f"index holds {index.ntotal} vectors for {len(docs)} documents")
        self._embeddings, self.index, self.docs = embeddings, index, list(docs)

    @property
    def embeddings(self) -> Embeddings:
        return self._embeddings

    def _select_relevance_score_fn(self):
        return lambda score: score  # already a cosine; LangChain's default would invert it

    def similarity_search_with_score_by_vector(
        self, embedding: Sequence[float], k: int = 4, **kwargs: Any
    ) -> list[tuple[Document, float]]:
        q = np.asarray(embedding, dtype=np.float32).reshape(1, -1)
        scores, rows = self.index.search(q, min(k, len(self.docs)))
        return [(self.docs[r], float(s)) for s, r in zip(scores[0], rows[0]) if r >= 0]

    def similarity_search_with_score(
        self, query: str, k: int = 4, **kwargs: Any
    ) -> list[tuple[Document, float]]:
        return self.similarity_search_with_score_by_vector(self._embeddings.embed_query(query), k)

    def similarity_search_by_vector(
        self, embedding: list[float], k: int = 4, **kwargs: Any
    ) -> list[Document]:
        return [d for d, _ in self.similarity_search_with_score_by_vector(embedding, k)]

    def similarity_search(self, query: str, k: int = 4, **kwargs: Any) -> list[Document]:
        return [d for d, _ in self.similarity_search_with_score(query, k)]

    def add_texts(
        self, texts: Iterable[str], metadatas: list[dict] | None = None, **kwargs: Any
    ) -> list[str]:
        raise NotImplementedError("the knowledge-base index is rebuilt from kb/, not added to")

    @classmethod
    def from_texts(
        cls,
        texts: list[str],
        embedding: Embeddings,
        metadatas: list[dict] | None = None,
        **kwargs: Any,
    ) -> FaissStore:
        import faiss

        vectors = np.asarray(embedding.embed_documents(texts), dtype=np.float32)
        index = faiss.IndexFlatIP(vectors.shape[1])
        index.add(vectors)
        metas = metadatas or [{} for _ in texts]
        return cls(
            embedding, index, [Document(page_content=t, metadata=m) for t, m in zip(texts, metas)]
        )
