"""DiffMFS: single-view images -> stereo pairs (paper sec. 3.2).

mono depth (``depth/``) -> alpha scaling (``scaling``) -> edge mask + forward warp (``edge_aware``,
``warp``) -> inpainting (``inpaint/``) -> :func:`booster.generate.single_view.single_view_to_stereo`;
the Ray Data fan-out to a store is :func:`booster.generate.fanout.run_generate`, pseudo-labels for an
existing store :func:`booster.generate.pseudo_label.pseudo_label_store`. Nothing heavy is imported here.
"""
