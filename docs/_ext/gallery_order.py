"""The order of the examples gallery: the order of the user guide's topics. An example
not listed comes after these, by file name."""

ORDER = [
    "plot_three_dof_transform.py",  # modes and the transform
    "plot_dipped_joint_impact.py",  # the impact model
    "plot_work_precision.py",  # integrators and accuracy
]


class GuideOrder:
    def __init__(self, src_dir: str) -> None:
        self.src_dir = src_dir

    def __call__(self, filename: str) -> tuple[int, str]:
        return (ORDER.index(filename) if filename in ORDER else len(ORDER), filename)

    def __repr__(self) -> str:  # sphinx-gallery keys its cache on this
        return f"<{type(self).__name__}>"
