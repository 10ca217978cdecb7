"""Results files, below every layer that reads or writes them: ``loader`` (the one
checked reader: every results file read back goes through it) and ``output`` (atomic
writes, images, manifests). Neither imports anything of the study or of scene curation."""

from gsnbv_jax.files import loader, output

__all__ = ["loader", "output"]
