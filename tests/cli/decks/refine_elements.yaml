# refine.elements names the tets of an existing mesh: tetfront run has none, so it refuses the
# deck before meshing and points to tetfront refine.
tetfront: 1
name: refine_elements
domain:
  shapes: [{sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}]
sizing: {default: 0.3}
refine: {elements: {file: small_sphere.yaml, levels: 1}}
