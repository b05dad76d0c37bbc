# trustfly::tsne: t-distributed stochastic neighbour embedding (van der Maaten & Hinton
# 2008; Barnes-Hut: van der Maaten 2014) for the post-hoc analysis of thesis 5.5
# (Fig. 5.7). Pure math: Eigen only, single-threaded, seeded, bit-for-bit repeatable.
trustfly_library(NAME tsne
  SOURCES
    src/params.cpp
    src/pca.cpp
    src/affinities.cpp
    src/quadtree.cpp
    src/gradient.cpp
    src/tsne.cpp
  DEPS trustfly::params Eigen3::Eigen)
