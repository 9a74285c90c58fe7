"""The thesis's figures redrawn from the project's own runs, for `amb report`.

Each module here draws one group of figures: it has draw(out_dir) -> list of Path, the images it wrote
into out_dir, named after the figures they reproduce (fig_4_1_flow_field.png, ...). The report calls every
module of this package in name order and links its images.
"""
