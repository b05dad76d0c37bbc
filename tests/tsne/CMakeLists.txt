# Unit tests of trustfly::tsne against independent results: finite-difference gradients,
# entropies recomputed from the returned rows, distances preserved by PCA, and Gaussian
# blobs with known labels. Fixed seeds only.
trustfly_test(NAME tsne_test
  SOURCES
    affinities_test.cpp
    gradient_test.cpp
    pca_test.cpp
    tsne_test.cpp
  DEPS trustfly::tsne
  TIMEOUT 600)
