"""Plant models: modal structural models (seed Eq. 1)."""

from gncrepro.models.modal import ModalModel, modal_model, model_from_dict

__all__ = ["ModalModel", "modal_model", "model_from_dict"]
