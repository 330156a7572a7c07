# tests/render: owned by the render work
