"""The model confronted with the DEM, stage by stage: the model at each run's measured scene and
the numbers that compare the two (vibrated.py: the vibrated beds; scene.py: the paper's scene;
ladder.py: the ladder of models and the kinetic theory's pieces at the scene's points; drag.py:
the drag models at the drag's points)."""
