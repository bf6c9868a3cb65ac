# A fuzz seed: scene meshes in both layouts, with object and mesh poses.
name: meshes
world:
  collision_objects:
    - id: tetrahedron
      pose: {position: [0.5, 0, 0], orientation: [0, 0, 0.3826834, 0.9238795]}
      meshes:
        - vertices: [{x: 0, y: 0, z: 0}, {x: 0.2, y: 0, z: 0}, {x: 0, y: 0.2, z: 0}, {x: 0, y: 0, z: 0.2}]
          triangles: [{vertex_indices: [0, 2, 1]}, {vertex_indices: [0, 1, 3]}, {vertex_indices: [0, 3, 2]},
                      {vertex_indices: [1, 2, 3]}]
        - vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
          triangles: [[0, 1, 2]]
      mesh_poses:
        - {position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}
        - position: {x: 0, y: 0, z: 1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
    - id: box
      operation: APPEND
      primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]
      primitive_poses: [{position: [0, 0.3, 0], orientation: [0, 0, 0, 1]}]
